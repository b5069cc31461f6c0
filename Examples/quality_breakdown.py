"""Where a quad mesh's edges more than 10 degrees off the metric's axes are, and how many of its
irregular vertices its boundary forces.

    python3 Examples/quality_breakdown.py MESH.vtu [METRIC_ARRAY]      (or pvpython)

MESH is any quad mesh with a 9-component metric tensor point array (default "Metric", the one
aqmesh writes). The alignment is measured as vtkQuadMeshQuality measures it (the angle of each
edge to the nearer axis of the log-Euclidean mean of its ends' tensors; edges where that mean is
isotropic are left out), and the edges more than 10 degrees off are split into those on the
boundary, those touching a boundary node, those one and two rings further in, and the rest, and
counted again where they touch an irregular interior vertex (valence other than 4). The 90th
percentile is within 10 degrees when the off edges are at most 10% of the measured ones
(docs/limits.md).

Valence: in any quad mesh, the sum over the interior vertices of (4 - their edges) equals
4 chi (chi = V - E + F, 1 minus the holes for a connected domain) plus the sum over the boundary
vertices of (their quads - 2). An interior vertex of a strictly convex quad mesh has at least
three edges, so when that sum is positive, at least that many interior vertices have valence 3:
the boundary's quads alone fix a floor under the share of irregular vertices. This holds for a
valid mesh (every edge in one or two quads, every quad strictly convex) whose boundary loops do not
touch: a vertex on two loops shifts the sum by 2.
"""

import collections
import math
import sys

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader


def eig(a, b, c):
    """Eigenvalues and the first unit eigenvector of [[a, b], [b, c]]."""
    m, d = 0.5 * (a + c), math.hypot(0.5 * (a - c), b)
    t = 0.5 * math.atan2(2.0 * b, a - c)
    return m + d, m - d, (math.cos(t), math.sin(t))


def log_tensor(a, b, c):
    l1, l2, (x, y) = eig(a, b, c)
    g1, g2 = math.log(l1), math.log(l2)
    return (g1 * x * x + g2 * y * y, (g1 - g2) * x * y, g1 * y * y + g2 * x * x)


CLASSES = ["on the boundary", "touching a boundary node", "one ring in", "two rings in", "further in"]


def read(path, array="Metric"):
    """The mesh and its metric array; exits with a message unless it has cells and the array."""
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    mesh = reader.GetOutput()
    metric = mesh.GetPointData().GetArray(array)
    if mesh.GetNumberOfCells() == 0 or metric is None or metric.GetNumberOfComponents() != 9:
        raise SystemExit("%s: no cells, or no 9-component metric point array %s" % (path, array))
    return mesh, metric


def topology(mesh):
    """(cells using each edge (a, b), a < b; each node's neighbours; the boundary nodes; each
    node's cells; whether every cell is a quad)."""
    uses, cells = collections.Counter(), collections.Counter()
    all_quads = True
    for c in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(c).GetPointIds()
        n = ids.GetNumberOfIds()
        all_quads = all_quads and n == 4
        for j in range(n):
            a, b = ids.GetId(j), ids.GetId((j + 1) % n)
            uses[(min(a, b), max(a, b))] += 1
            cells[a] += 1
    neighbours = collections.defaultdict(set)
    boundary = set()
    for (a, b), k in uses.items():
        neighbours[a].add(b)
        neighbours[b].add(a)
        if k == 1:
            boundary.update((a, b))
    return uses, neighbours, boundary, cells, all_quads


def breakdown(mesh, metric):
    """(edges, boundary edges, edges with axes, off edges per class, of them at an irregular vertex)."""
    logs = []
    for i in range(mesh.GetNumberOfPoints()):
        t = metric.GetTuple9(i)
        logs.append(log_tensor(t[0], t[1], t[4]))
    uses, neighbours, boundary, _, _ = topology(mesh)
    ring = {v: 0 for v in boundary}  # graph distance to the boundary
    queue = collections.deque(boundary)
    while queue:
        v = queue.popleft()
        for w in neighbours[v]:
            if w not in ring:
                ring[w] = ring[v] + 1
                queue.append(w)
    irregular = {v for v in neighbours if v not in boundary and len(neighbours[v]) != 4}
    off, off_irregular, measured = collections.Counter(), collections.Counter(), 0
    for (a, b), k in uses.items():
        la, lb = logs[a], logs[b]
        l1, l2, (x, y) = eig(*[0.5 * (p + q) for p, q in zip(la, lb)])
        if math.exp(0.5 * (l1 - l2)) <= 1.0 + 1e-6:
            continue  # isotropic (sizes within 1e-6, aqm::IsotropyTolerance): no axes
        measured += 1
        pa, pb = mesh.GetPoint(a), mesh.GetPoint(b)
        dx, dy = pb[0] - pa[0], pb[1] - pa[1]
        angle = math.degrees(math.atan2(abs(-y * dx + x * dy), abs(x * dx + y * dy)))
        angle = min(angle, 90.0 - angle)
        if angle <= 10.0:
            continue
        cls = 0 if k == 1 else min(4, min(ring[a], ring[b]) + 1)
        off[cls] += 1
        off_irregular[cls] += a in irregular or b in irregular
    boundary_edges = sum(1 for k in uses.values() if k == 1)
    return len(uses), boundary_edges, measured, off, off_irregular


def valence(mesh):
    """(interior vertices, irregular ones, valence-3 ones, sum over the interior of (4 - edges),
    4 chi, sum over the boundary of (quads - 2)); None unless every cell is a quad."""
    uses, neighbours, boundary, quads, all_quads = topology(mesh)
    if not all_quads:
        return None
    interior = [v for v in neighbours if v not in boundary]
    chi = len(neighbours) - len(uses) + mesh.GetNumberOfCells()
    edges = {v: len(neighbours[v]) for v in neighbours}
    return (len(interior), sum(1 for v in interior if edges[v] != 4), sum(1 for v in interior if edges[v] == 3),
            sum(4 - edges[v] for v in interior), 4 * chi, sum(quads[v] - 2 for v in boundary))


def main(argv):
    if len(argv) not in (1, 2):
        raise SystemExit(__doc__)
    mesh, metric = read(*argv)
    edges, boundary_edges, measured, off, off_irregular = breakdown(mesh, metric)
    total = sum(off.values())
    print("%s: %d edges (%d on the boundary), %d with axes; more than 10 degrees off: %.1f%% of them (%d)"
          % (argv[0], edges, boundary_edges, measured, 100.0 * total / max(measured, 1), total))
    for i, name in enumerate(CLASSES):
        print("  %-26s %5.1f%%  (%d; at an irregular vertex %d)"
              % (name, 100.0 * off[i] / max(measured, 1), off[i], off_irregular[i]))
    v = valence(mesh)
    if v is not None:
        interior, irregular, three, total, four_chi, excess = v
        print("valence: %d interior vertices, %d irregular (%.2f%%), %d of valence 3; sum of (4 - edges) %d ="
              " 4 chi %d + boundary's (quads - 2) %d" % (interior, irregular, 100.0 * irregular / max(interior, 1),
                                                          three, total, four_chi, excess))
        if total > 0:
            print("  so at least %d interior vertices of valence 3 with these boundary quads: %.2f%%"
                  % (total, 100.0 * total / max(interior, 1)))


if __name__ == "__main__":
    main(sys.argv[1:])
