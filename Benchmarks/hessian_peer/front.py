"""The front of Data/front_solution.vtp, u = tanh(10 (y - 0.5 - 0.15 sin 2 pi x)) on the unit square,
and what an adapted mesh of it is worth: the error of u's interpolant on the mesh.

    python3 front.py measure MESH          one line of JSON: vertices, elements, L2 and largest error
    python3 front.py sample IN.vtu OUT.vtu  IN's mesh with u (exact) as point data, for a next turn
    python3 front.py tomsh IN.vtp OUT.msh   IN's triangles in FreeFem++'s mesh format (so that
                                            both meshers start from the same triangulation)

MESH is aqmesh's .vtu (quads: Q1, the bilinear interpolant of u's values at the corners) or FreeFem++'s
.msh (triangles: P1).  The error u - I u is integrated with the same kind of rule on both: a 3 x 3
Gauss rule on each quad (through its bilinear map), Strang and Fix's 7-point rule on each triangle
(both exact for polynomials of degree 5); the largest error is the largest at those points.  Runs
under /usr/bin/python3 with Debian's VTK module (python3-paraview or python3-vtk9); no numpy.
"""

import json
import math
import sys


def law(x, y):
    return math.tanh(10.0 * (y - 0.5 - 0.15 * math.sin(2.0 * math.pi * x)))


def read_msh(path):
    """FreeFem++'s savemesh format: nv nt ne, then the vertices (x y label), the triangles (1-based)."""
    with open(path) as f:
        words = f.read().split()
    nv, nt = int(words[0]), int(words[1])
    at = 3
    points = []
    for _ in range(nv):
        points.append((float(words[at]), float(words[at + 1])))
        at += 3
    cells = []
    for _ in range(nt):
        cells.append(tuple(int(words[at + k]) - 1 for k in range(3)))
        at += 4
    return points, cells


def read_vtu(path):
    import vtk

    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    if g.GetNumberOfPoints() == 0:
        raise SystemExit("cannot read a mesh from " + path)
    points = [g.GetPoint(i)[:2] for i in range(g.GetNumberOfPoints())]
    cells = []
    for c in range(g.GetNumberOfCells()):
        ids = g.GetCell(c).GetPointIds()
        cells.append(tuple(ids.GetId(k) for k in range(ids.GetNumberOfIds())))
    return points, cells


# Gauss-Legendre, 3 points on [0, 1].
G3 = [(0.5 - 0.5 * math.sqrt(0.6), 5.0 / 18.0), (0.5, 8.0 / 18.0), (0.5 + 0.5 * math.sqrt(0.6), 5.0 / 18.0)]
# Strang and Fix's 7-point rule on the reference triangle (barycentric a, b; weights summing to 1).
_a1, _b1 = 0.059715871789770, 0.470142064105115
_a2, _b2 = 0.797426985353087, 0.101286507323456
T7 = [((1.0 / 3.0, 1.0 / 3.0), 0.225)]
T7 += [(p, 0.132394152788506) for p in ((_a1, _b1), (_b1, _a1), (_b1, _b1))]
T7 += [(p, 0.125939180544827) for p in ((_a2, _b2), (_b2, _a2), (_b2, _b2))]


def errors(points, cells):
    u = [law(x, y) for x, y in points]
    sq, worst, area = 0.0, 0.0, 0.0
    for c in cells:
        p = [points[i] for i in c]
        v = [u[i] for i in c]
        if len(c) == 3:
            det = abs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]))
            for (s, t), w in T7:
                r = 1.0 - s - t
                x = r * p[0][0] + s * p[1][0] + t * p[2][0]
                y = r * p[0][1] + s * p[1][1] + t * p[2][1]
                e = law(x, y) - (r * v[0] + s * v[1] + t * v[2])
                sq += 0.5 * det * w * e * e
                worst = max(worst, abs(e))
            area += 0.5 * det
        elif len(c) == 4:
            for s, ws in G3:
                for t, wt in G3:
                    n = ((1 - s) * (1 - t), s * (1 - t), s * t, (1 - s) * t)
                    x = sum(n[k] * p[k][0] for k in range(4))
                    y = sum(n[k] * p[k][1] for k in range(4))
                    # The bilinear map's Jacobian at (s, t).
                    xs = (1 - t) * (p[1][0] - p[0][0]) + t * (p[2][0] - p[3][0])
                    ys = (1 - t) * (p[1][1] - p[0][1]) + t * (p[2][1] - p[3][1])
                    xt = (1 - s) * (p[3][0] - p[0][0]) + s * (p[2][0] - p[1][0])
                    yt = (1 - s) * (p[3][1] - p[0][1]) + s * (p[2][1] - p[1][1])
                    det = abs(xs * yt - xt * ys)
                    e = law(x, y) - sum(n[k] * v[k] for k in range(4))
                    sq += ws * wt * det * e * e
                    worst = max(worst, abs(e))
                    area += ws * wt * det
        else:
            raise SystemExit("a cell of %d points" % len(c))
    return math.sqrt(sq), worst, area


def main(argv):
    if len(argv) == 3 and argv[1] == "measure":
        path = argv[2]
        points, cells = read_msh(path) if path.endswith(".msh") else read_vtu(path)
        used = sorted({i for c in cells for i in c})
        l2, worst, area = errors(points, cells)
        print(json.dumps({"Mesh": path, "Vertices": len(used), "Elements": len(cells),
                          "Kind": "triangles" if len(cells[0]) == 3 else "quads",
                          "L2": l2, "Max": worst, "Area": area}))
    elif len(argv) == 4 and argv[1] == "sample":
        import vtk

        r = vtk.vtkXMLUnstructuredGridReader()
        r.SetFileName(argv[2])
        r.Update()
        g = r.GetOutput()
        u = vtk.vtkDoubleArray()
        u.SetName("u")
        for i in range(g.GetNumberOfPoints()):
            x, y, _ = g.GetPoint(i)
            u.InsertNextValue(law(x, y))
        g.GetPointData().AddArray(u)
        w = vtk.vtkXMLUnstructuredGridWriter()
        w.SetFileName(argv[3])
        w.SetInputData(g)
        if not w.Write():
            raise SystemExit("cannot write " + argv[3])
    elif len(argv) == 4 and argv[1] == "tomsh":
        import vtk

        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(argv[2])
        r.Update()
        pd = r.GetOutput()
        points = [pd.GetPoint(i)[:2] for i in range(pd.GetNumberOfPoints())]
        triangles = []
        for c in range(pd.GetNumberOfCells()):
            ids = pd.GetCell(c).GetPointIds()
            if ids.GetNumberOfIds() != 3:
                raise SystemExit("not a triangle: cell %d" % c)
            a, b, d = (ids.GetId(k) for k in range(3))
            (xa, ya), (xb, yb), (xd, yd) = points[a], points[b], points[d]
            if (xb - xa) * (yd - ya) - (xd - xa) * (yb - ya) < 0:
                b, d = d, b  # counter-clockwise
            triangles.append((a, b, d))
        count = {}
        for t in triangles:
            for k in range(3):
                e = (t[k], t[(k + 1) % 3])
                key = (min(e), max(e))
                count[key] = count.get(key, 0) + 1
        boundary = [(t[k], t[(k + 1) % 3]) for t in triangles for k in range(3)
                    if count[(min(t[k], t[(k + 1) % 3]), max(t[k], t[(k + 1) % 3]))] == 1]
        on = {v for e in boundary for v in e}
        with open(argv[3], "w") as f:
            f.write("%d %d %d\n" % (len(points), len(triangles), len(boundary)))
            for i, (x, y) in enumerate(points):
                f.write("%.17g %.17g %d\n" % (x, y, 1 if i in on else 0))
            for t in triangles:
                f.write("%d %d %d 0\n" % (t[0] + 1, t[1] + 1, t[2] + 1))
            for a, b in boundary:
                f.write("%d %d 1\n" % (a + 1, b + 1))
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
