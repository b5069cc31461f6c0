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


def breakdown(path, array="Metric"):
    """(edges, boundary edges, edges with axes, off edges per class, of them at an irregular vertex)."""
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    mesh = reader.GetOutput()
    metric = mesh.GetPointData().GetArray(array)
    if mesh.GetNumberOfCells() == 0 or metric is None or metric.GetNumberOfComponents() != 9:
        raise SystemExit("%s: no cells, or no 9-component metric point array %s" % (path, array))
    logs = []
    for i in range(mesh.GetNumberOfPoints()):
        t = metric.GetTuple9(i)
        logs.append(log_tensor(t[0], t[1], t[4]))
    uses = collections.Counter()
    for c in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(c).GetPointIds()
        n = ids.GetNumberOfIds()
        for j in range(n):
            a, b = ids.GetId(j), ids.GetId((j + 1) % n)
            uses[(min(a, b), max(a, b))] += 1
    neighbours = collections.defaultdict(set)
    boundary = set()
    for (a, b), k in uses.items():
        neighbours[a].add(b)
        neighbours[b].add(a)
        if k == 1:
            boundary.update((a, b))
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


def valence(path):
    """(interior vertices, irregular ones, valence-3 ones, sum over the interior of (4 - edges),
    4 chi, sum over the boundary of (quads - 2)); None unless every cell is a quad."""
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    mesh = reader.GetOutput()
    uses, quads = collections.Counter(), collections.Counter()
    for c in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(c).GetPointIds()
        if ids.GetNumberOfIds() != 4:
            return None
        for j in range(4):
            a, b = ids.GetId(j), ids.GetId((j + 1) % 4)
            uses[(min(a, b), max(a, b))] += 1
            quads[a] += 1
    edges = collections.Counter()
    boundary = set()
    for (a, b), k in uses.items():
        edges[a] += 1
        edges[b] += 1
        if k == 1:
            boundary.update((a, b))
    interior = [v for v in edges if v not in boundary]
    chi = len(edges) - len(uses) + mesh.GetNumberOfCells()
    return (len(interior), sum(1 for v in interior if edges[v] != 4), sum(1 for v in interior if edges[v] == 3),
            sum(4 - edges[v] for v in interior), 4 * chi, sum(quads[v] - 2 for v in boundary))


def main(argv):
    if len(argv) not in (1, 2):
        raise SystemExit(__doc__)
    edges, boundary_edges, measured, off, off_irregular = breakdown(*argv)
    total = sum(off.values())
    print("%s: %d edges (%d on the boundary), %d with axes; more than 10 degrees off: %.1f%% of them (%d)"
          % (argv[0], edges, boundary_edges, measured, 100.0 * total / max(measured, 1), total))
    for i, name in enumerate(CLASSES):
        print("  %-26s %5.1f%%  (%d; at an irregular vertex %d)"
              % (name, 100.0 * off[i] / max(measured, 1), off[i], off_irregular[i]))
    v = valence(argv[0])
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
