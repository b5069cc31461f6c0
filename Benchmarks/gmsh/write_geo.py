"""Write a Gmsh .geo for one benchmark case: the domain of Data/<case>.vtp and its analytic metric.

    pvpython --no-mpi Benchmarks/gmsh/write_geo.py Data/<case>.vtp <case> OUT.geo [--boundary=segments|chains]

The domain's boundary loops are taken from the .vtp itself: the boundary edges of the polygonal
cells (background-mesh cases) or the polylines (closed-loops cases).  The largest loop is the
outer Curve Loop (counter-clockwise), the others holes of the Plane Surface (clockwise).

--boundary=segments (default): every input point of a loop is a Gmsh Point and every boundary
  segment a Gmsh Line, so every input point is a mesh node.
--boundary=chains: the loop is cut at its corners (turning by more than 30 degrees, aqmesh's
  default feature angle); a straight corner-to-corner chain becomes one Line, a curved one one
  Spline through its input points (a loop without corners, e.g. a circle, one closed Spline).
  The input points are then no longer forced to be mesh nodes, as in aqmesh, which keeps the
  corners and puts its other boundary nodes anywhere on the polyline.

The metric is a MathEvalAniso background field built from laws.py, i.e. from the same strings the
measurement evaluates; before writing, the law is checked against the file's "Metric" array. A
case of laws.FUNCTION_LAWS (no closed formula: the step's intersected layers) gets the file's
"Metric" array instead, as a tensor view (OUT.pos, a PostView background field).
The Gmsh options (BAMG, blossom full-quad recombination, ...) are written at the end.
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import laws  # noqa: E402

from vtkmodules.vtkCommonCore import vtkIdList  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

FEATURE_ANGLE = 30.0  # degrees, aqmesh's --feature-angle default


def read(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    if pd.GetNumberOfPoints() == 0:
        raise SystemExit("cannot read " + path)
    return pd


def cells(ca):
    out = []
    ids = vtkIdList()
    ca.InitTraversal()
    while ca.GetNextCell(ids):
        out.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
    return out


def boundary_edges(pd):
    """Undirected boundary segments (a, b) of the domain."""
    polys = cells(pd.GetPolys())
    if polys:
        count = {}
        for c in polys:
            for k in range(len(c)):
                a, b = c[k], c[(k + 1) % len(c)]
                key = (min(a, b), max(a, b))
                count[key] = count.get(key, 0) + 1
        return [e for e, n in count.items() if n == 1]
    edges = set()
    for line in cells(pd.GetLines()):
        for a, b in zip(line[:-1], line[1:]):
            if a != b:
                edges.add((min(a, b), max(a, b)))
    return sorted(edges)


def chain_loops(edges):
    """Closed loops (point id lists, no repeated end) from undirected segments."""
    adj = {}
    for a, b in edges:
        adj.setdefault(a, []).append(b)
        adj.setdefault(b, []).append(a)
    bad = [v for v, n in adj.items() if len(n) != 2]
    if bad:
        raise SystemExit("boundary is not a set of simple loops (vertex %d has %d segments)" % (bad[0], len(adj[bad[0]])))
    seen = set()
    loops = []
    for start in sorted(adj):
        if start in seen:
            continue
        loop = [start]
        seen.add(start)
        prev, cur = start, adj[start][0]
        while cur != start:
            loop.append(cur)
            seen.add(cur)
            nxt = adj[cur][0] if adj[cur][0] != prev else adj[cur][1]
            prev, cur = cur, nxt
        loops.append(loop)
    return loops


def signed_area(xy, loop):
    a = 0.0
    for k in range(len(loop)):
        x0, y0 = xy[loop[k]]
        x1, y1 = xy[loop[(k + 1) % len(loop)]]
        a += x0 * y1 - x1 * y0
    return 0.5 * a


def inside(p, xy, loop):
    x, y = p
    res = False
    for k in range(len(loop)):
        x0, y0 = xy[loop[k]]
        x1, y1 = xy[loop[(k + 1) % len(loop)]]
        if (y0 > y) != (y1 > y) and x0 + (y - y0) * (x1 - x0) / (y1 - y0) > x:
            res = not res
    return res


def corners(xy, loop):
    """Positions in loop where the boundary turns by more than FEATURE_ANGLE."""
    out = []
    n = len(loop)
    for k in range(n):
        p0, p1, p2 = xy[loop[k - 1]], xy[loop[k]], xy[loop[(k + 1) % n]]
        a0 = math.atan2(p1[1] - p0[1], p1[0] - p0[0])
        a1 = math.atan2(p2[1] - p1[1], p2[0] - p1[0])
        turn = abs(math.degrees(math.remainder(a1 - a0, 2.0 * math.pi)))
        if turn > FEATURE_ANGLE:
            out.append(k)
    return out


def straight(xy, piece, tol=1e-9):
    """True when every point of piece lies on the segment between its end points."""
    (x0, y0), (x1, y1) = xy[piece[0]], xy[piece[-1]]
    length = math.hypot(x1 - x0, y1 - y0)
    if length == 0.0:
        return False  # a closed piece
    for p in piece[1:-1]:
        x, y = xy[p]
        if abs((x1 - x0) * (y - y0) - (y1 - y0) * (x - x0)) / length > tol * length:
            return False
    return True


def check_law(pd, case):
    """Largest relative difference between the law and the file's Metric array."""
    f = laws.tensor_function(case)
    arr = pd.GetPointData().GetArray("Metric")
    worst = 0.0
    for i in range(pd.GetNumberOfPoints()):
        x, y, _ = pd.GetPoint(i)
        m = arr.GetTuple9(i)
        want = f(x, y)
        scale = max(abs(m[0]), abs(m[4]))
        got = (m[0], m[1], m[4])
        worst = max(worst, max(abs(g - w) for g, w in zip(got, want)) / scale)
    return worst


def write_tensor_view(pd, path):
    """The file's Metric array as a Gmsh tensor view (TT elements), each polygon fanned into
    triangles."""
    metric = pd.GetPointData().GetArray("Metric")
    with open(path, "w") as fh:
        fh.write('View "metric" {\n')
        for c in cells(pd.GetPolys()):
            for k in range(1, len(c) - 1):
                tri = (c[0], c[k], c[k + 1])
                xs = ",".join("%.17g,%.17g,0" % pd.GetPoint(i)[:2] for i in tri)
                ts = ",".join(",".join("%.17g" % v for v in metric.GetTuple9(i)) for i in tri)
                fh.write("TT(%s){%s};\n" % (xs, ts))
        fh.write("};\n")


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    mode = "segments"
    for a in argv:
        if a.startswith("--boundary="):
            mode = a.split("=", 1)[1]
    if mode not in ("segments", "chains"):
        raise SystemExit("--boundary=segments|chains")
    if len(args) != 3:
        raise SystemExit(__doc__)
    vtp, case, out = args
    pd = read(vtp)
    dev = check_law(pd, case)
    if dev > 1e-9:
        raise SystemExit("%s: the law of laws.py differs from the file's Metric by %.3g" % (case, dev))

    xy = [pd.GetPoint(i)[:2] for i in range(pd.GetNumberOfPoints())]
    loops = chain_loops(boundary_edges(pd))
    loops.sort(key=lambda l: -abs(signed_area(xy, l)))
    outer = loops[0]
    for hole in loops[1:]:
        if not inside(xy[hole[0]], xy, outer):
            raise SystemExit("loop at point %d is outside the outer loop" % hole[0])
        if any(inside(xy[hole[0]], xy, other) for other in loops[1:] if other is not hole):
            raise SystemExit("nested holes are not supported")
    # outer loop counter-clockwise, holes clockwise
    loops = [l if (signed_area(xy, l) > 0) == (i == 0) else l[::-1] for i, l in enumerate(loops)]

    w = []
    w.append("// %s: domain of %s, metric of laws.py (written by write_geo.py, boundary: %s)"
             % (case, os.path.basename(vtp), mode))
    if case in laws.LAWS:
        w.append("// M = e1 e1^T/h1^2 + e2 e2^T/h2^2, h_i the final edge lengths: %s"
                 % laws.LAWS[case])
    point_tag = {}

    def point(pid):
        if pid not in point_tag:
            point_tag[pid] = len(point_tag) + 1
            x, y = xy[pid]
            w.append("Point(%d) = {%.17g, %.17g, 0};" % (point_tag[pid], x, y))
        return point_tag[pid]

    ncurves = {"Line": 0, "Spline": 0}
    curve_tag = 0
    loop_tags = []
    for li, loop in enumerate(loops):
        n = len(loop)
        if mode == "segments":
            pieces = [[loop[k], loop[(k + 1) % n]] for k in range(n)]
        else:
            cs = corners(xy, loop)
            if not cs:
                pieces = [loop + [loop[0]]]  # smooth closed loop (a circle): one closed curve
            else:
                pieces = []
                for j, c in enumerate(cs):
                    m = (cs[(j + 1) % len(cs)] - c) % n or n
                    pieces.append([loop[(c + i) % n] for i in range(m + 1)])
        tags = []
        for piece in pieces:
            curve_tag += 1
            if len(piece) == 2 or straight(xy, piece):
                kind, ids = "Line", [piece[0], piece[-1]]
            else:
                kind, ids = "Spline", piece
            ncurves[kind] += 1
            ptags = [point(p) for p in ids]
            w.append("%s(%d) = {%s};" % (kind, curve_tag, ", ".join(map(str, ptags))))
            tags.append(curve_tag)
        w.append("Curve Loop(%d) = {%s};" % (li + 1, ", ".join(map(str, tags))))
        loop_tags.append(li + 1)
    w.append("Plane Surface(1) = {%s};" % ", ".join(map(str, loop_tags)))
    w.append("")
    if case in laws.LAWS:
        m11, m12, m22 = laws.tensor_strings(case)
        w.append("Field[1] = MathEvalAniso;")
        w.append('Field[1].M11 = "%s";' % m11)
        w.append('Field[1].M12 = "%s";' % m12)
        w.append('Field[1].M13 = "0";')
        w.append('Field[1].M22 = "%s";' % m22)
        w.append('Field[1].M23 = "0";')
        w.append('Field[1].M33 = "1";')
    else:
        # No closed formula: the file's Metric array as a tensor view on its cells (split into
        # triangles), interpolated linearly by Gmsh.
        pos = os.path.splitext(out)[0] + ".pos"
        write_tensor_view(pd, pos)
        w.append('Merge "%s";' % os.path.basename(pos))
        w.append("Field[1] = PostView;")
        w.append("Field[1].ViewIndex = 0;")
    w.append("Background Field = 1;")
    w.append("")
    w.append("Mesh.MeshSizeExtendFromBoundary = 0;")
    w.append("Mesh.MeshSizeFromPoints = 0;")
    w.append("Mesh.MeshSizeFromCurvature = 0;")
    w.append("Mesh.Algorithm = 7;             // BAMG, the anisotropic 2D mesher")
    w.append("Mesh.RecombineAll = 1;")
    w.append("Mesh.RecombinationAlgorithm = 3; // blossom full-quad")
    # The full-quad algorithm already meshes at twice the size, recombines, splits every element
    # into quads and recombines again: its output is all quads.  Subdivision (1) on top of it would
    # split every quad into four once more, i.e. four times the elements the metric asks for.
    w.append("Mesh.SubdivisionAlgorithm = 0;")
    with open(out, "w") as fh:
        fh.write("\n".join(w) + "\n")
    print("%s (%s): %d loops, %d points, %d lines, %d splines, law vs Metric %.1e"
          % (case, mode, len(loops), len(point_tag), ncurves["Line"], ncurves["Spline"], dev))


if __name__ == "__main__":
    main(sys.argv[1:])
