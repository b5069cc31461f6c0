#!/usr/bin/python3
"""Generate the test inputs of the anisotropic quad mesher (XML PolyData, z = 0).

Run with Debian's python3 (ParaView 5.11 vtkmodules):

    /usr/bin/python3 Data/make_cases.py            # write every case into Data/
    /usr/bin/python3 Data/make_cases.py --check    # read the files back and verify them
    /usr/bin/python3 Data/make_cases.py --out DIR  # write into DIR instead

Metric convention (project wide): the final quad edge length is h_i along the unit
eigenvector e_i, and M = sum_i e_i e_i^T / h_i^2.  Point-data arrays on every case:

    X2          3 comps, unit, z = 0: the MINOR axis, direction along which cells are short
    BaseSize    1 comp: short edge length h2 (along X2)
    AspectRatio 1 comp, >= 1: h1 / h2, h1 = long edge length, along e1 = X2 rotated +90 deg
    Metric      9 comps, row-major 3x3: in-plane block M, M_zz = 1, other z entries 0

The output is deterministic: same input numbers, same writer settings, no timestamps.
"""

import cmath
import math
import os
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkDelaunay2D
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

HERE = os.path.dirname(os.path.abspath(__file__))

# ----------------------------------------------------------------------------------------------
# small geometry helpers
# ----------------------------------------------------------------------------------------------


def unit(vx, vy):
    n = math.hypot(vx, vy)
    return (vx / n, vy / n)


def metric_tensor(x2, base, aspect):
    """Row-major 3x3 metric from minor axis X2 (short size base) and aspect ratio."""
    ax, ay = x2
    bx, by = -ay, ax  # e1, the long direction
    h2 = base
    h1 = base * aspect
    w1 = 1.0 / (h1 * h1)
    w2 = 1.0 / (h2 * h2)
    mxx = w1 * bx * bx + w2 * ax * ax
    mxy = w1 * bx * by + w2 * ax * ay
    myy = w1 * by * by + w2 * ay * ay
    return (mxx, mxy, 0.0, mxy, myy, 0.0, 0.0, 0.0, 1.0)


def polygon_area(pts):
    """Signed (shoelace) area of a closed polygon given without repeated end point."""
    a = 0.0
    n = len(pts)
    for i in range(n):
        x0, y0 = pts[i]
        x1, y1 = pts[(i + 1) % n]
        a += x0 * y1 - x1 * y0
    return 0.5 * a


def point_in_polygon(p, poly):
    """Even-odd ray casting test."""
    x, y = p
    inside = False
    n = len(poly)
    for i in range(n):
        x0, y0 = poly[i]
        x1, y1 = poly[(i + 1) % n]
        if (y0 > y) != (y1 > y):
            xc = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
            if xc > x:
                inside = not inside
    return inside


def segments_cross(p, q, r, s):
    """Proper or touching intersection of segments pq and rs (shared end points excluded by caller)."""

    def orient(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    d1 = orient(r, s, p)
    d2 = orient(r, s, q)
    d3 = orient(p, q, r)
    d4 = orient(p, q, s)
    if ((d1 > 0) != (d2 > 0)) and ((d3 > 0) != (d4 > 0)) and d1 != 0 and d2 != 0 and d3 != 0 and d4 != 0:
        return True

    def on_seg(a, b, c):
        return min(a[0], b[0]) <= c[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= c[1] <= max(a[1], b[1])

    if d1 == 0 and on_seg(r, s, p):
        return True
    if d2 == 0 and on_seg(r, s, q):
        return True
    if d3 == 0 and on_seg(p, q, r):
        return True
    if d4 == 0 and on_seg(p, q, s):
        return True
    return False


def sample_segment(a, b, spacing):
    """Points of segment a->b at spacing <= spacing, a included, b excluded."""
    n = max(1, int(math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / spacing - 1e-9)))
    return [(a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n) for k in range(n)], n


def sample_arc(c, r, t0, t1, spacing):
    """Points of the arc c + r(cos t, sin t), t0 -> t1, spacing <= spacing, start included, end excluded."""
    n = max(1, int(math.ceil(abs(t1 - t0) * r / spacing - 1e-9)))
    pts = []
    for k in range(n):
        t = t0 + (t1 - t0) * k / n
        pts.append((c[0] + r * math.cos(t), c[1] + r * math.sin(t)))
    return pts, n


# ----------------------------------------------------------------------------------------------
# polydata assembly
# ----------------------------------------------------------------------------------------------


def make_polydata(points, polys=(), lines=(), verts=(), metric=None):
    """points: list of (x, y); polys/lines/verts: lists of id lists; metric(i, x, y) -> (X2, base, aspect)."""
    pd = vtkPolyData()
    vp = vtkPoints()
    vp.SetDataTypeToDouble()
    vp.SetNumberOfPoints(len(points))
    for i, (x, y) in enumerate(points):
        vp.SetPoint(i, x, y, 0.0)
    pd.SetPoints(vp)

    def cells(lst):
        ca = vtkCellArray()
        for ids in lst:
            ca.InsertNextCell(len(ids))
            for pid in ids:
                ca.InsertCellPoint(pid)
        return ca

    if verts:
        pd.SetVerts(cells(verts))
    if lines:
        pd.SetLines(cells(lines))
    if polys:
        pd.SetPolys(cells(polys))

    n = len(points)
    ax2 = vtkDoubleArray()
    ax2.SetName("X2")
    ax2.SetNumberOfComponents(3)
    ax2.SetNumberOfTuples(n)
    abs_ = vtkDoubleArray()
    abs_.SetName("BaseSize")
    abs_.SetNumberOfComponents(1)
    abs_.SetNumberOfTuples(n)
    aar = vtkDoubleArray()
    aar.SetName("AspectRatio")
    aar.SetNumberOfComponents(1)
    aar.SetNumberOfTuples(n)
    am = vtkDoubleArray()
    am.SetName("Metric")
    am.SetNumberOfComponents(9)
    am.SetNumberOfTuples(n)
    for i, (x, y) in enumerate(points):
        x2, base, aspect = metric(i, x, y)
        x2 = unit(*x2)
        ax2.SetTuple3(i, x2[0], x2[1], 0.0)
        abs_.SetValue(i, base)
        aar.SetValue(i, aspect)
        am.SetTuple9(i, *metric_tensor(x2, base, aspect))
    pdat = pd.GetPointData()
    pdat.AddArray(ax2)
    pdat.AddArray(abs_)
    pdat.AddArray(aar)
    pdat.AddArray(am)
    pdat.SetActiveVectors("X2")
    pdat.SetActiveTensors("Metric")
    return pd


def write(pd, path):
    w = vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(pd)
    w.SetDataModeToAppended()
    w.SetEncodeAppendedData(False)  # raw binary appended block
    w.SetCompressorTypeToZLib()
    w.SetCompressionLevel(5)
    w.SetHeaderTypeToUInt64()
    w.SetIdTypeToInt64()
    w.SetByteOrderToLittleEndian()
    if w.Write() != 1:
        raise RuntimeError("failed to write " + path)


def ccw(points, ids):
    pts = [points[i] for i in ids]
    return list(ids) if polygon_area(pts) > 0 else list(reversed(ids))


# ----------------------------------------------------------------------------------------------
# case 1: paper Figure 10, disk background mesh, hyperbola metric
# ----------------------------------------------------------------------------------------------

DISK_R = 50.0
DISK_NB = 240


def case_fig10_disk():
    pts = []
    for k in range(DISK_NB):
        t = 2.0 * math.pi * k / DISK_NB
        pts.append((DISK_R * math.cos(t), DISK_R * math.sin(t)))
    spacing = 2.5
    nrings = int(round(DISK_R / spacing)) - 1  # rings at 47.5, 45, ..., 2.5
    for j in range(1, nrings + 1):
        r = DISK_R - spacing * j
        m = max(3, int(round(2.0 * math.pi * r / spacing)))
        off = 0.5 * (j % 2)  # stagger alternate rings
        for k in range(m):
            t = 2.0 * math.pi * (k + off) / m
            pts.append((r * math.cos(t), r * math.sin(t)))
    pts.append((0.0, 0.0))

    src = vtkPolyData()
    vp = vtkPoints()
    vp.SetDataTypeToDouble()
    for x, y in pts:
        vp.InsertNextPoint(x, y, 0.0)
    src.SetPoints(vp)
    dl = vtkDelaunay2D()
    dl.SetInputData(src)
    dl.SetAlpha(0.0)
    dl.SetTolerance(1e-9)
    dl.SetOffset(5.0)
    dl.BoundingTriangulationOff()
    dl.Update()
    out = dl.GetOutput()
    if out.GetNumberOfPoints() != len(pts):
        raise RuntimeError("Delaunay2D changed the point set")
    tris = []
    idl = vtkIdList()
    polys = out.GetPolys()
    polys.InitTraversal()
    while polys.GetNextCell(idl):
        if idl.GetNumberOfIds() != 3:
            raise RuntimeError("non-triangle from Delaunay2D")
        tris.append(ccw(pts, [idl.GetId(0), idl.GetId(1), idl.GetId(2)]))

    # sanity: every triangle inside the 240-gon, boundary edges exactly the 240-gon
    edge_count = {}
    for t in tris:
        a = polygon_area([pts[i] for i in t])
        if a <= 1e-8:
            raise RuntimeError("degenerate triangle %r area %g" % (t, a))
        for e in range(3):
            key = tuple(sorted((t[e], t[(e + 1) % 3])))
            edge_count[key] = edge_count.get(key, 0) + 1
    bnd = sorted(k for k, v in edge_count.items() if v == 1)
    want = sorted(tuple(sorted((k, (k + 1) % DISK_NB))) for k in range(DISK_NB))
    if bnd != want:
        raise RuntimeError("disk boundary is not the 240-gon (%d boundary edges)" % len(bnd))
    if any(v > 2 for v in edge_count.values()):
        raise RuntimeError("non-manifold edge in disk triangulation")

    def metric(i, x, y):
        return (y + 80.0, x + 80.0), 2.2, 3.0 + x / 50.0

    return make_polydata(pts, polys=tris, metric=metric)


# ----------------------------------------------------------------------------------------------
# case 2: paper Figure 11 in spirit, closed loops + interior vertices
# ----------------------------------------------------------------------------------------------

F11_HOLE_C = (240.0, 150.0)
F11_HOLE_R = 60.0
F11_ARC_C = (600.0, 150.0)
F11_ARC_R = 150.0
F11_LEN = 750.0  # total length: the size laws run from x = 0 to x = F11_LEN
F11_SEG_SPACING = 6.0  # straight edges
F11_CURVE_SPACING = 3.0  # semicircle and hole


def f11_boundary_pieces():
    """Continuous outer boundary and hole of case 2 as (kind, data) pieces."""
    return [
        ("seg", ((0.0, 0.0), (600.0, 0.0))),
        ("arc", (F11_ARC_C, F11_ARC_R, -0.5 * math.pi, 0.5 * math.pi)),
        ("seg", ((600.0, 300.0), (0.0, 300.0))),
        ("seg", ((0.0, 300.0), (0.0, 0.0))),
        ("circle", (F11_HOLE_C, F11_HOLE_R)),
    ]


def f11_nearest_normal(x, y):
    """Normal of the nearest point of the continuous boundary of case 2 and the two best distances."""
    cands = f11_distances(x, y)
    return cands[0][1], cands[0][0], cands[1][0]


def f11_distances(x, y):
    """(distance, unit normal) to each piece of the continuous boundary of case 2, nearest first."""
    cands = []
    for kind, data in f11_boundary_pieces():
        if kind == "seg":
            (ax, ay), (bx, by) = data
            dx, dy = bx - ax, by - ay
            t = max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)))
            px, py = ax + t * dx, ay + t * dy
            cands.append((math.hypot(x - px, y - py), unit(dy, -dx)))
        elif kind == "arc":
            c, r, t0, t1 = data
            t = math.atan2(y - c[1], x - c[0])
            if t0 <= t <= t1:
                d = abs(math.hypot(x - c[0], y - c[1]) - r)
                cands.append((d, unit(x - c[0], y - c[1])))
            # otherwise the arc end points are the segment end points, already covered
        else:
            c, r = data
            d = abs(math.hypot(x - c[0], y - c[1]) - r)
            cands.append((d, unit(x - c[0], y - c[1])))
    cands.sort(key=lambda v: v[0])
    return cands


F11_INTERIOR = [
    (45.0, 150.0),
    (90.0, 45.0),
    (90.0, 255.0),
    (240.0, 270.0),
    (360.0, 60.0),
    (360.0, 240.0),
    (420.0, 150.0),
    (630.0, 150.0),
    (675.0, 75.0),
    (675.0, 225.0),
]


def case_fig11_domain():
    # outer loop, counter-clockwise: bottom edge, right semicircle, top edge, left edge
    outer = []  # (x, y, normal)
    seg, _ = sample_segment((0.0, 0.0), (600.0, 0.0), F11_SEG_SPACING)
    outer += [(p, (0.0, -1.0)) for p in seg]
    arc, _ = sample_arc(F11_ARC_C, F11_ARC_R, -0.5 * math.pi, 0.5 * math.pi, F11_CURVE_SPACING)
    outer += [(p, unit(p[0] - F11_ARC_C[0], p[1] - F11_ARC_C[1])) for p in arc]
    seg, _ = sample_segment((600.0, 300.0), (0.0, 300.0), F11_SEG_SPACING)
    outer += [(p, (0.0, 1.0)) for p in seg]
    seg, _ = sample_segment((0.0, 300.0), (0.0, 0.0), F11_SEG_SPACING)
    outer += [(p, (-1.0, 0.0)) for p in seg]
    # corners (0,0) and (0,300): the normal is the bisector of the two edge normals
    fixed = []
    for p, nrm in outer:
        if p == (0.0, 0.0):
            nrm = unit(-1.0, -1.0)
        elif p == (0.0, 300.0):
            nrm = unit(-1.0, 1.0)
        fixed.append((p, nrm))
    outer = fixed
    # hole, clockwise (orientation is irrelevant for the mesher)
    hole, _ = sample_arc(F11_HOLE_C, F11_HOLE_R, 0.0, -2.0 * math.pi, F11_CURVE_SPACING)
    hole = [(p, unit(p[0] - F11_HOLE_C[0], p[1] - F11_HOLE_C[1])) for p in hole]

    pts = []
    normals = []
    lines = []
    for loop in (outer, hole):
        start = len(pts)
        for p, nrm in loop:
            pts.append(p)
            normals.append(nrm)
        lines.append(list(range(start, len(pts))) + [start])
    verts = []
    for p in F11_INTERIOR:
        nrm, d0, d1 = f11_nearest_normal(*p)
        # thresholds scale with the geometry (3 x the original 5 and 10): at least 30 from the
        # boundary and a margin of 15 between the two nearest pieces (off the medial axis)
        if d1 - d0 < 15.0 or d0 < 30.0:
            raise RuntimeError("interior point %r too close to boundary or medial axis" % (p,))
        verts.append([len(pts)])
        pts.append(p)
        normals.append(nrm)

    def metric(i, x, y):
        return normals[i], 10.0 - 5.0 * x / F11_LEN, 3.0 - x / F11_LEN

    return make_polydata(pts, lines=lines, verts=verts, metric=metric)


# ----------------------------------------------------------------------------------------------
# case 3: rectangle, constant metric at 30 degrees
# ----------------------------------------------------------------------------------------------


def structured_quads(xs, ys):
    pts = [(x, y) for y in ys for x in xs]
    nx = len(xs)
    quads = []
    for j in range(len(ys) - 1):
        for i in range(nx - 1):
            a = j * nx + i
            quads.append([a, a + 1, a + 1 + nx, a + nx])
    return pts, quads


def case_rect30():
    xs = [10.0 * i for i in range(13)]
    ys = [10.0 * j for j in range(9)]
    pts, quads = structured_quads(xs, ys)
    t = math.radians(120.0)
    x2 = (math.cos(t), math.sin(t))

    def metric(i, x, y):
        return x2, 2.5, 4.0

    return make_polydata(pts, polys=quads, metric=metric)


# ----------------------------------------------------------------------------------------------
# case 4: boundary layer at y = 0
# ----------------------------------------------------------------------------------------------


def geometric_rows(height, first, last_target):
    """Row heights first * r^k summing to height, row count chosen so the last is closest to last_target."""
    best = None
    for n in range(2, 400):
        lo, hi = 1.0 + 1e-12, 2.0
        if first * n >= height:
            break
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            s = first * (mid ** n - 1.0) / (mid - 1.0)
            if s > height:
                hi = mid
            else:
                lo = mid
        r = 0.5 * (lo + hi)
        err = abs(first * r ** (n - 1) - last_target)
        if best is None or err < best[0]:
            best = (err, n, r)
    _, n, r = best
    ys = [0.0]
    for k in range(n):
        ys.append(ys[-1] + first * r ** k)
    ys[-1] = height
    return ys


BL_HX = 2.5


def bl_hy(y):
    return 0.1 + 0.06 * y


def case_boundary_layer():
    xs = [2.0 * i for i in range(51)]
    ys = geometric_rows(40.0, 0.05, 2.0)
    pts, quads = structured_quads(xs, ys)

    def metric(i, x, y):
        hy = bl_hy(y)
        if hy <= BL_HX:
            return (0.0, 1.0), hy, max(1.0, BL_HX / hy)
        return (1.0, 0.0), BL_HX, hy / BL_HX  # never reached on [0, 40]

    return make_polydata(pts, polys=quads, metric=metric)


# ----------------------------------------------------------------------------------------------
# case 5: L-shaped domain with three holes, closed loops only
# ----------------------------------------------------------------------------------------------


def polygon_loop(corners, spacing):
    pts = []
    for k in range(len(corners)):
        seg, _ = sample_segment(corners[k], corners[(k + 1) % len(corners)], spacing)
        pts += seg
    return pts


def case_holes_reentrant():
    outer = polygon_loop([(0.0, 0.0), (100.0, 0.0), (100.0, 50.0), (50.0, 50.0), (50.0, 100.0), (0.0, 100.0)], 5.0)
    c1, _ = sample_arc((25.0, 25.0), 8.0, 0.0, -2.0 * math.pi, 1.5)
    c2, _ = sample_arc((75.0, 25.0), 6.0, 0.0, -2.0 * math.pi, 1.5)
    d = 6.0 * math.sqrt(2.0)  # half diagonal of the 12 x 12 square
    sq = polygon_loop([(25.0, 75.0 + d), (25.0 + d, 75.0), (25.0, 75.0 - d), (25.0 - d, 75.0)], 5.0)  # clockwise
    pts = []
    lines = []
    for loop in (outer, c1, c2, sq):
        start = len(pts)
        pts += loop
        lines.append(list(range(start, len(pts))) + [start])
    t = math.radians(110.0)
    x2 = (math.cos(t), math.sin(t))

    def metric(i, x, y):
        return x2, 2.0 + 0.02 * x, 2.0

    return make_polydata(pts, lines=lines, metric=metric)


# ----------------------------------------------------------------------------------------------
# case 6: tiny unit square
# ----------------------------------------------------------------------------------------------


def case_tiny_square():
    pts = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    tris = [[0, 1, 2], [0, 2, 3]]

    def metric(i, x, y):
        return (1.0, 0.0), 0.1, 1.0

    return make_polydata(pts, polys=tris, metric=metric)


# ----------------------------------------------------------------------------------------------
# case 7: a thin anisotropic band (a shock) across a square
# ----------------------------------------------------------------------------------------------

SHOCK_SIZE = 100.0


def shock_law(x, y):
    """Along the curve y = 50 + 12 sin(2 pi x / 100): elements 4 long along it and 0.6 across it,
    growing smoothly (a cubic in the distance) to isotropic size 4 at distance 10 from it."""
    k = 2.0 * math.pi / SHOCK_SIZE
    yc = 50.0 + 12.0 * math.sin(k * x)
    slope = 12.0 * k * math.cos(k * x)
    d = abs(y - yc) / math.sqrt(1.0 + slope * slope)
    t = min(1.0, d / 10.0)
    h2 = 0.6 + 3.4 * t * t * (3.0 - 2.0 * t)
    return unit(-slope, 1.0), h2, 4.0 / h2


def case_shock_band():
    xs = [1.0 * i for i in range(int(SHOCK_SIZE) + 1)]
    pts, quads = structured_quads(xs, xs)

    def metric(i, x, y):
        return shock_law(x, y)

    return make_polydata(pts, polys=quads, metric=metric)


# ----------------------------------------------------------------------------------------------
# case 8: a wall-resolved layer around a cylinder (a curved wall bulging into the domain)
# ----------------------------------------------------------------------------------------------

CYL_R = 0.5
CYL_OUTER = 2.0
CYL_N = 200


def cylinder_law(x, y):
    """Normal size 1e-3 + 0.1 d at distance d from the wall (aspect ratio 50 there), tangential
    size 0.05 + 0.02 d, isotropic where the normal size would exceed the tangential one."""
    r = math.hypot(x, y)
    d = max(0.0, r - CYL_R)
    ht = 0.05 + 0.02 * d
    hn = min(1e-3 + 0.1 * d, ht)
    return unit(x, y), hn, ht / hn


def case_cylinder_layer():
    radii = [CYL_R]
    while radii[-1] < CYL_OUTER:
        r = radii[-1]
        radii.append(min(CYL_OUTER, r + cylinder_law(r, 0.0)[1]))
    if CYL_OUTER - radii[-2] < 0.5 * (radii[-2] - radii[-3]):
        del radii[-2]  # no sliver ring at the outer circle
    pts = []
    for r in radii:
        for k in range(CYL_N):
            t = 2.0 * math.pi * k / CYL_N
            pts.append((r * math.cos(t), r * math.sin(t)))
    quads = []
    for i in range(len(radii) - 1):
        for k in range(CYL_N):
            a, b = i * CYL_N + k, i * CYL_N + (k + 1) % CYL_N
            quads.append([a, a + CYL_N, b + CYL_N, b])  # counter-clockwise

    def metric(i, x, y):
        return cylinder_law(x, y)

    return make_polydata(pts, polys=quads, metric=metric)


# ----------------------------------------------------------------------------------------------
# case 9: a wall-resolved layer around an airfoil (curved walls and a sharp trailing edge)
# ----------------------------------------------------------------------------------------------

AF_BETA = math.radians(12.0)  # trailing-edge angle
AF_MU = complex(-0.08, 0.03)  # centre of the Karman-Trefftz circle: thickness and camber
AF_N = 240  # points around the airfoil and around every ring
AF_OUTER = 3.0  # the outer ring's distance from mid-chord


def _karman_trefftz(zeta, n):
    a = (zeta + 1.0) ** n
    b = (zeta - 1.0) ** n
    return n * (a + b) / (a - b)


def airfoil_map():
    """(rho, k) -> the point of ring rho (1: the wall) at angle step k of a Karman-Trefftz O-grid,
    scaled so that the chord runs from (0, 0) to (1, 0): the map is conformal, so the grid is
    orthogonal; the trailing edge (k = 0 on the wall) is a corner of angle AF_BETA."""
    n = 2.0 - AF_BETA / math.pi
    r = abs(1.0 - AF_MU)
    t0 = cmath.phase(1.0 - AF_MU)
    zte = complex(n, 0.0)  # the map's limit at zeta = 1
    wall = [_karman_trefftz(AF_MU + r * cmath.exp(1j * (t0 + 2.0 * math.pi * k / 4096)), n)
            for k in range(1, 4096)]
    zle = max(wall, key=lambda z: abs(z - zte))
    scale = 1.0 / (zte - zle)

    def point(rho, k):
        if rho == 1.0 and k == 0:
            return (1.0, 0.0)
        zeta = AF_MU + rho * r * cmath.exp(1j * (t0 + 2.0 * math.pi * k / AF_N))
        z = (_karman_trefftz(zeta, n) - zle) * scale
        return (z.real, z.imag)

    return point


def _nearest_on_segment(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    t = min(1.0, max(0.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy)))
    q = (a[0] + t * dx, a[1] + t * dy)
    return math.hypot(p[0] - q[0], p[1] - q[1]), q


def airfoil_law(wall):
    """The law at distance d from the airfoil polygon `wall`: normal size 5e-4 + 0.12 d (the
    short side along the direction from the nearest wall point; at the wall, the bisector of its
    segments' normals), tangential size 0.02 + 0.08 d (aspect ratio 40 at the wall), isotropic
    from d = 0.49 on."""
    m = len(wall)
    normals = []
    for k in range(m):
        a, b, c = wall[k - 1], wall[k], wall[(k + 1) % m]
        n1 = unit(b[1] - a[1], a[0] - b[0])
        n2 = unit(c[1] - b[1], b[0] - c[0])
        normals.append(unit(n1[0] + n2[0], n1[1] + n2[1]))

    def law(i, x, y):
        if i < m:
            d, nrm = 0.0, normals[i]
        else:
            d, q = min(_nearest_on_segment((x, y), wall[k], wall[(k + 1) % m]) for k in range(m))
            nrm = unit(x - q[0], y - q[1])
        ht = 0.02 + 0.08 * d
        hn = min(5e-4 + 0.12 * d, ht)
        return nrm, hn, ht / hn

    return law


def airfoil_rings():
    point = airfoil_map()
    rhos = [1.0]
    step = 4e-4
    while math.hypot(point(rhos[-1], AF_N // 2)[0] - 0.5, point(rhos[-1], AF_N // 2)[1]) < AF_OUTER:
        rhos.append(rhos[-1] + step)
        step *= 1.12
    return [[point(rho, k) for k in range(AF_N)] for rho in rhos]


def case_airfoil_layer():
    rings = airfoil_rings()
    pts = [p for ring in rings for p in ring]
    quads = []
    for i in range(len(rings) - 1):
        for k in range(AF_N):
            a, b = i * AF_N + k, i * AF_N + (k + 1) % AF_N
            quads.append(ccw(pts, [a, b, b + AF_N, a + AF_N]))
    return make_polydata(pts, polys=quads, metric=airfoil_law(rings[0]))


# ----------------------------------------------------------------------------------------------
# a solution instead of a metric: the input of the metric from a Hessian (vtkHessianMetric)
# ----------------------------------------------------------------------------------------------

FRONT_N = 31


def front_law(x, y):
    """A front along y = 0.5 + 0.15 sin(2 pi x), of width about 0.1."""
    return math.tanh(10.0 * (y - 0.5 - 0.15 * math.sin(2.0 * math.pi * x)))


def crossing_law(x, y):
    """The front turned by 90 degrees: along x = 0.5 + 0.15 sin(2 pi y)."""
    return front_law(y, x)


def case_front_solution():
    """The unit square as FRONT_N x FRONT_N points, each square split into two triangles (the
    diagonals alternating), carrying the point arrays u = front_law and v = crossing_law (a second
    field, for the metric of several) and no metric: an analytic stand-in for a coarse first
    solve."""
    pts = [(i / (FRONT_N - 1.0), j / (FRONT_N - 1.0)) for j in range(FRONT_N) for i in range(FRONT_N)]
    tris = []
    for j in range(FRONT_N - 1):
        for i in range(FRONT_N - 1):
            a = j * FRONT_N + i
            b, c, d = a + 1, a + FRONT_N + 1, a + FRONT_N
            tris += [[a, b, c], [a, c, d]] if (i + j) % 2 == 0 else [[a, b, d], [b, c, d]]
    pd = vtkPolyData()
    vp = vtkPoints()
    vp.SetDataTypeToDouble()
    u = vtkDoubleArray()
    u.SetName("u")
    v = vtkDoubleArray()
    v.SetName("v")
    for x, y in pts:
        vp.InsertNextPoint(x, y, 0.0)
        u.InsertNextValue(front_law(x, y))
        v.InsertNextValue(crossing_law(x, y))
    pd.SetPoints(vp)
    ca = vtkCellArray()
    for t in tris:
        ca.InsertNextCell(3)
        for pid in t:
            ca.InsertCellPoint(pid)
    pd.SetPolys(ca)
    pd.GetPointData().AddArray(u)
    pd.GetPointData().AddArray(v)
    pd.GetPointData().SetActiveScalars("u")
    return pd


def check_solution(path):
    """The front's file: its u and v against their laws, its triangles' area."""
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    u = pd.GetPointData().GetArray("u")
    v = pd.GetPointData().GetArray("v")
    problems = []
    if u is None or v is None:
        return ["no array u or v"]
    worst = max(max(abs(u.GetValue(i) - front_law(*pd.GetPoint(i)[:2])),
                    abs(v.GetValue(i) - crossing_law(*pd.GetPoint(i)[:2])))
                for i in range(pd.GetNumberOfPoints()))
    area = 0.0
    for ids in cell_lists(pd.GetPolys()):
        area += polygon_area([pd.GetPoint(k)[:2] for k in ids])
    print("%s: %d points, %d triangles, area %.12g, u and v off their laws by %.3g"
          % (os.path.basename(path), pd.GetNumberOfPoints(), pd.GetNumberOfPolys(), area, worst))
    if worst > 1e-12:
        problems.append("u or v off its law")
    if abs(area - 1.0) > 1e-12:
        problems.append("area %g, not 1" % area)
    return problems


# ----------------------------------------------------------------------------------------------
# cases 11 and 12: a backward-facing step with a layer on each wall, its metric the intersection
# of the walls' (right), or of a faulty intersection (spiky)
# ----------------------------------------------------------------------------------------------

STEP_X, STEP_Y = 1.0, 0.5  # the step's top corner; the channel is [0, L] x [0, 1]
STEP_H0, STEP_GROWTH, STEP_HT = 0.0025, 0.15, 0.05  # normal size at a wall, its growth, far size


def step_walls(length):
    """The walls as segments: the inlet's floor, the step's face, the floor behind it, the top."""
    return [((0.0, STEP_Y), (STEP_X, STEP_Y)), ((STEP_X, STEP_Y), (STEP_X, 0.0)),
            ((STEP_X, 0.0), (length, 0.0)), ((0.0, 1.0), (length, 1.0))]


def eig2(a, b, c):
    """Eigenvalues l1 >= l2 of [[a, b], [b, c]] and the unit eigenvector of l1."""
    m, d = 0.5 * (a + c), math.hypot(0.5 * (a - c), b)
    t = 0.5 * math.atan2(2.0 * b, a - c)
    return m + d, m - d, (math.cos(t), math.sin(t))


def wall_tensor(p, wall):
    """(xx, xy, yy) of one wall's layer at p: size h0 + growth d across (d the distance to the
    segment, measured from its nearest point, so radial around its ends), the far size along."""
    (ax, ay), (bx, by) = wall
    dx, dy = bx - ax, by - ay
    rx, ry = p[0] - ax, p[1] - ay
    t = (rx * dx + ry * dy) / (dx * dx + dy * dy)
    if 0.0 < t < 1.0:  # across the segment: its normal (exactly, not from a rounded projection)
        nx, ny = unit(-dy, dx)
        d = rx * nx + ry * ny
        nx, ny, d = (nx, ny, d) if d >= 0.0 else (-nx, -ny, -d)
    else:  # beyond an end: radial from it
        if t >= 1.0:
            rx, ry = p[0] - bx, p[1] - by
        d = math.hypot(rx, ry)
        nx, ny = unit(rx, ry) if d > 0.0 else unit(-dy, dx)
    hn = min(STEP_H0 + STEP_GROWTH * d, STEP_HT)
    wn, wt = 1.0 / (hn * hn), 1.0 / (STEP_HT * STEP_HT)
    return (wn * nx * nx + wt * ny * ny, (wn - wt) * nx * ny, wn * ny * ny + wt * nx * nx)


def intersect_metrics(m1, m2):
    """The largest metric inside both (the smallest sizes of both in every direction), by
    simultaneous reduction: with L the Cholesky factor of m1, S = L^-1 m2 L^-T is symmetric, and
    the result is L Q max(Lambda, 1) Q^T L^T for S = Q Lambda Q^T."""
    a, b, c = m1
    l11 = math.sqrt(a)
    l21 = b / l11
    l22 = math.sqrt(c - l21 * l21)
    i11, i21, i22 = 1.0 / l11, -l21 / (l11 * l22), 1.0 / l22  # L^-1 (lower triangular)
    p, q, r = m2
    s11 = i11 * i11 * p
    s12 = i11 * (i21 * p + i22 * q)
    s22 = i21 * i21 * p + 2.0 * i21 * i22 * q + i22 * i22 * r
    e1, e2, (x, y) = eig2(s11, s12, s22)
    e1, e2 = max(e1, 1.0), max(e2, 1.0)
    t11, t12, t22 = e1 * x * x + e2 * y * y, (e1 - e2) * x * y, e1 * y * y + e2 * x * x
    return (l11 * l11 * t11, l11 * (l21 * t11 + l22 * t12),
            l21 * l21 * t11 + 2.0 * l21 * l22 * t12 + l22 * l22 * t22)


def faulty_intersection(m1, m2):
    """A plausible user's mistake, kept for the spiky case: the eigenvectors of m1^-1 m2 taken from
    its first row, which roundoff decides where the two tensors are nearly proportional (around the
    step's corner, where two walls' nearest point is the same), so that neighbouring points get
    sizes of unrelated directions and magnitudes."""
    a, b, c = m1
    p, q, r = m2
    det = a * c - b * b
    n11, n12 = (c * p - b * q) / det, (c * q - b * r) / det
    n21, n22 = (a * q - b * p) / det, (a * r - b * q) / det
    tr, dt = n11 + n22, n11 * n22 - n12 * n21
    disc = math.sqrt(max(0.0, 0.25 * tr * tr - dt))
    vs = []
    for lam in (0.5 * tr + disc, 0.5 * tr - disc):
        if abs(n12) > 1e-14 * (abs(n11) + abs(n22)):
            vs.append(unit(n12, lam - n11))
        elif abs(n21) > 1e-14 * (abs(n11) + abs(n22)):
            vs.append(unit(lam - n22, n21))
        else:
            vs.append((1.0, 0.0) if not vs else (0.0, 1.0))
    if abs(vs[0][0] * vs[1][1] - vs[0][1] * vs[1][0]) < 1e-9:
        vs[1] = (-vs[0][1], vs[0][0])

    def form(m, v):
        return m[0] * v[0] * v[0] + 2.0 * m[1] * v[0] * v[1] + m[2] * v[1] * v[1]

    lam = [max(form(m1, v), form(m2, v)) for v in vs]
    (p11, p21), (p12, p22) = vs
    dp = p11 * p22 - p12 * p21
    rows = [(p22 / dp, -p12 / dp), (-p21 / dp, p11 / dp)]  # P^-1
    return tuple(sum(lam[k] * rows[k][u] * rows[k][w] for k in range(2))
                 for (u, w) in ((0, 0), (0, 1), (1, 1)))


def walls_law(x, y, walls, intersect=intersect_metrics):
    """(X2, BaseSize, AspectRatio) of the far field's isotropic metric intersected with every
    wall's layer."""
    m = (1.0 / (STEP_HT * STEP_HT), 0.0, 1.0 / (STEP_HT * STEP_HT))
    for wall in walls:
        m = intersect(m, wall_tensor((x, y), wall))
    l1, l2, x2 = eig2(*m)
    return x2, 1.0 / math.sqrt(l1), math.sqrt(l1 / l2)


def step_law(x, y, length=6.0, intersect=intersect_metrics):
    return walls_law(x, y, step_walls(length), intersect)


def graded_lines(lo, hi, walls, first, ratio, far):
    """Grid lines on [lo, hi]: from each of `walls` outwards, spacing `first` growing by `ratio`
    up to `far`, merged with uniform lines `far` apart (none closer than first / 2)."""
    xs = {lo, hi}
    for w in walls:
        for sign in (-1.0, 1.0):
            s, h = w, first
            while lo <= s <= hi:
                xs.add(round(s, 12))
                s += sign * h
                h = min(h * ratio, far)
    k = int(round((hi - lo) / far))
    xs.update(round(lo + (hi - lo) * i / k, 12) for i in range(k + 1))
    out = [lo]
    for v in sorted(xs)[1:]:
        if v - out[-1] > 0.5 * first:
            out.append(v)
    out[-1] = hi
    return out


def step_case(length, first, intersect):
    """The channel [0, length] x [0, 1] less the step [0, 1] x [0, 0.5], as the quads of a grid
    graded towards the walls (and the step's face, on both sides of it)."""
    xs = graded_lines(0.0, length, [STEP_X], first, 1.12, STEP_HT)
    ys = graded_lines(0.0, 1.0, [0.0, STEP_Y, 1.0], first, 1.12, STEP_HT)
    pts, quads = structured_quads(xs, ys)
    quads = [q for q in quads if not all(pts[i][0] <= STEP_X and pts[i][1] <= STEP_Y for i in q)]
    used = sorted(set(i for q in quads for i in q))
    index = {old: new for new, old in enumerate(used)}
    pts = [pts[i] for i in used]
    quads = [[index[i] for i in q] for q in quads]
    return make_polydata(pts, polys=quads,
                         metric=lambda i, x, y: step_law(x, y, length, intersect))


def case_step_layers():
    return step_case(6.0, 0.002, intersect_metrics)


def case_spiky_step():
    return step_case(2.0, 0.008, faulty_intersection)


# ----------------------------------------------------------------------------------------------
# case 13: a backward-facing ramp of 45 degrees with the step's layers on each wall
# ----------------------------------------------------------------------------------------------

RAMP_LENGTH, RAMP_ANGLE = 6.0, 45.0  # the channel's length; the ramp's slope, degrees
RAMP_FOOT = STEP_X + STEP_Y / math.tan(math.radians(RAMP_ANGLE))  # where the ramp meets the floor


def ramp_floor(x):
    if x <= STEP_X:
        return STEP_Y
    if x >= RAMP_FOOT:
        return 0.0
    return STEP_Y * (RAMP_FOOT - x) / (RAMP_FOOT - STEP_X)


def ramp_walls():
    """The inlet's floor, the ramp, the floor behind it, the top."""
    return [((0.0, STEP_Y), (STEP_X, STEP_Y)), ((STEP_X, STEP_Y), (RAMP_FOOT, 0.0)),
            ((RAMP_FOOT, 0.0), (RAMP_LENGTH, 0.0)), ((0.0, 1.0), (RAMP_LENGTH, 1.0))]


def ramp_law(x, y):
    return walls_law(x, y, ramp_walls())


def case_ramp_layers():
    """The channel [0, 6] x [0, 1] whose floor falls from 0.5 to 0 along a ramp of 45 degrees
    from x = 1, as the quads of a grid mapped between the floor and the top: vertical lines graded
    towards the ramp's ends, on each of them points graded towards both walls."""
    first = 0.002
    xs = graded_lines(0.0, RAMP_LENGTH, [STEP_X, RAMP_FOOT], first, 1.12, STEP_HT)
    etas = graded_lines(0.0, 1.0, [0.0, 1.0], first, 1.12, STEP_HT)
    pts = [(x, ramp_floor(x) + (1.0 - ramp_floor(x)) * e) for e in etas for x in xs]
    _, quads = structured_quads(xs, etas)
    return make_polydata(pts, polys=quads, metric=lambda i, x, y: ramp_law(x, y))


# ----------------------------------------------------------------------------------------------
# materials: four regions (a cell array "Region") with interfaces the mesh must follow
# ----------------------------------------------------------------------------------------------

MAT_CENTRE = (70.0, 0.0)
MAT_R = 30.0
MAT_INCLUSION = (165.0, 50.0)
MAT_INCLUSION_R = 12.0


def materials_law(x, y):
    t = math.radians(110.0)
    return (math.cos(t), math.sin(t)), 2.0 + 0.01 * x, 3.0


def case_materials():
    """The rectangle [0,200]x[0,100] as five polygons of four regions: region 2 the half disk of
    radius 30 on the bottom side centred at (70,0), region 4 the disk of radius 12 centred at
    (165,50), region 3 the part right of the line from (130,0) to (110,100) around that disk (two
    polygons, split by the line x = 165), region 1 the rest; straight sides sampled every 5 at
    most, the arcs every 2."""
    pts = []
    index = {}

    def pid(p):
        key = (round(p[0], 12), round(p[1], 12))
        if key not in index:
            index[key] = len(pts)
            pts.append(p)
        return index[key]

    def line(a, b, spacing=5.0):
        seg, _ = sample_segment(a, b, spacing)
        return [pid(p) for p in seg]

    def arc(c, r, t0, t1):
        """The arc's points from t0 to t1, both ends included."""
        a, _ = sample_arc(c, r, t0, t1, 2.0)
        return [pid(p) for p in a] + [pid((c[0] + r * math.cos(t1), c[1] + r * math.sin(t1)))]

    half = arc(MAT_CENTRE, MAT_R, 0.0, math.pi)  # (100,0) .. (40,0)
    cx, cy = MAT_INCLUSION
    bottom, top = (cx, cy - MAT_INCLUSION_R), (cx, cy + MAT_INCLUSION_R)
    right_arc = arc(MAT_INCLUSION, MAT_INCLUSION_R, -0.5 * math.pi, 0.5 * math.pi)  # bottom .. top
    left_arc = arc(MAT_INCLUSION, MAT_INCLUSION_R, 0.5 * math.pi, 1.5 * math.pi)  # top .. bottom
    left = (line((0.0, 0.0), (40.0, 0.0)) + list(reversed(half))[:-1] + line((100.0, 0.0), (130.0, 0.0))
            + line((130.0, 0.0), (110.0, 100.0)) + line((110.0, 100.0), (0.0, 100.0))
            + line((0.0, 100.0), (0.0, 0.0)))
    disk = line((40.0, 0.0), (100.0, 0.0)) + half[:-1]
    right_of_line = (line((130.0, 0.0), (cx, 0.0)) + line((cx, 0.0), bottom) + list(reversed(left_arc))[:-1]
                     + line(top, (cx, 100.0)) + line((cx, 100.0), (110.0, 100.0))
                     + line((110.0, 100.0), (130.0, 0.0)))
    right_of_seam = (line((cx, 0.0), (200.0, 0.0)) + line((200.0, 0.0), (200.0, 100.0))
                     + line((200.0, 100.0), (cx, 100.0)) + line((cx, 100.0), top)
                     + list(reversed(right_arc))[:-1] + line(bottom, (cx, 0.0)))
    inclusion = right_arc[:-1] + left_arc[:-1]
    polys = [ccw(pts, left), ccw(pts, disk), ccw(pts, right_of_line), ccw(pts, right_of_seam),
             ccw(pts, inclusion)]
    pd = make_polydata(pts, polys=polys, metric=lambda i, x, y: materials_law(x, y))
    region = vtkIntArray()
    region.SetName("Region")
    for label in (1, 2, 3, 3, 4):
        region.InsertNextValue(label)
    pd.GetCellData().AddArray(region)
    return pd


# ----------------------------------------------------------------------------------------------
# periodic_channel: a wavy channel periodic in x (aqmesh --periodic 100,0), layers at both walls
# ----------------------------------------------------------------------------------------------

CHANNEL_PERIOD = 100.0
CHANNEL_HEIGHT = 50.0
CHANNEL_WAVE = 8.0


def channel_wall(x):
    """The bottom wall's height and slope at x (the top wall is it raised by CHANNEL_HEIGHT): a
    crest at the inlet and the outlet, where the wall is level and the sides meet it square."""
    k = 2.0 * math.pi / CHANNEL_PERIOD
    return CHANNEL_WAVE * math.cos(k * x), -CHANNEL_WAVE * k * math.sin(k * x)


def channel_law(x, y):
    """Across the nearer wall (its normal at the same x) 0.8 + 0.25 d at height d above it, at
    most 6; along it 6: aspect ratio 7.5 at the walls, 1 in the core. Periodic in x."""
    yb, slope = channel_wall(x)
    d = min(y - yb, yb + CHANNEL_HEIGHT - y)
    h = min(6.0, 0.8 + 0.25 * max(0.0, d))
    return unit(-slope, 1.0), h, 6.0 / h


def case_periodic_channel():
    """The channel between the walls y = 8 cos(2 pi x / 100) and 50 above it, for x in [0, 100],
    as 50 x 40 quads (columns every 2, rows evenly between the walls); its left and right sides
    have the same points, 100 apart."""
    nx, ny = 50, 40
    pts = []
    for j in range(ny + 1):
        for i in range(nx + 1):
            x = CHANNEL_PERIOD * i / nx
            yb = channel_wall(x)[0] if 0 < i < nx else CHANNEL_WAVE
            pts.append((x, yb + CHANNEL_HEIGHT * j / ny))
    quads = []
    for j in range(ny):
        for i in range(nx):
            a = j * (nx + 1) + i
            quads.append([a, a + 1, a + 2 + nx, a + 1 + nx])
    return make_polydata(pts, polys=quads, metric=lambda i, x, y: channel_law(x, y))


# ----------------------------------------------------------------------------------------------
# periodic_sector: a sector of a rotor, periodic by a rotation (aqmesh --periodic-rotation 0,0,45)
# ----------------------------------------------------------------------------------------------

SECTOR_DEGREES = 45.0


def sector_law(x, y):
    """Radial cells 0.015 + 0.12 (2 - r) across (fine at the air gap, r = 2), 0.1 along the arcs
    where that is shorter: aspect ratio 6.7 at r = 2, 1 from r = 1.29 in."""
    r = math.hypot(x, y)
    h = 0.015 + 0.12 * (2.0 - r)
    return unit(x, y), h, max(1.0, 0.1 / h)


def case_periodic_sector():
    """The sector 1 <= r <= 2, 0 <= angle <= 45 degrees as 20 x 30 polar quads (rows evenly in r,
    columns every 1.5 degrees); its straight sides have the same radii, the side at 45 degrees is
    the first rotated."""
    nr, nt = 20, 30
    pts = []
    for j in range(nr + 1):
        r = 1.0 + j / nr
        for i in range(nt + 1):
            t = math.radians(SECTOR_DEGREES * i / nt)
            pts.append((r * math.cos(t), r * math.sin(t)) if i < nt else
                       (r * math.sqrt(0.5), r * math.sqrt(0.5)))
    quads = []
    for j in range(nr):
        for i in range(nt):
            a = j * (nt + 1) + i
            quads.append([a, a + 1 + nt, a + 2 + nt, a + 1])
    return make_polydata(pts, polys=quads, metric=lambda i, x, y: sector_law(x, y))


SOLUTIONS = [("front_solution.vtp", case_front_solution)]

CASES = [
    ("fig10_disk.vtp", case_fig10_disk),
    ("fig11_domain.vtp", case_fig11_domain),
    ("rect30.vtp", case_rect30),
    ("boundary_layer.vtp", case_boundary_layer),
    ("holes_reentrant.vtp", case_holes_reentrant),
    ("tiny_square.vtp", case_tiny_square),
    ("shock_band.vtp", case_shock_band),
    ("cylinder_layer.vtp", case_cylinder_layer),
    ("airfoil_layer.vtp", case_airfoil_layer),
    ("step_layers.vtp", case_step_layers),
    ("spiky_step.vtp", case_spiky_step),
    ("ramp_layers.vtp", case_ramp_layers),
    ("materials.vtp", case_materials),
    ("periodic_channel.vtp", case_periodic_channel),
    ("periodic_sector.vtp", case_periodic_sector),
]

# expected domain areas (of the polygonal/ sampled domains, computed independently of the files)


def _ngon_area(r, n):
    return 0.5 * n * r * r * math.sin(2.0 * math.pi / n)


def _sampled_circle_area(r, spacing):
    n = max(1, int(math.ceil(2.0 * math.pi * r / spacing - 1e-9)))
    return _ngon_area(r, n)


def _f11_expected():
    # written from the case description: rectangle 600 x 300, semicircle of radius 150 sampled at
    # most every 3 units, hole of radius 60 sampled at most every 3 units
    n = int(math.ceil(math.pi * 150.0 / 3.0 - 1e-9))
    half = 0.5 * n * 150.0 ** 2 * math.sin(math.pi / n)  # sampled semicircle fan from the centre
    return 600.0 * 300.0 + half - _sampled_circle_area(60.0, 3.0)


EXPECTED_AREA = {
    "fig10_disk.vtp": _ngon_area(DISK_R, DISK_NB),
    "fig11_domain.vtp": _f11_expected(),
    "rect30.vtp": 120.0 * 80.0,
    "boundary_layer.vtp": 100.0 * 40.0,
    "holes_reentrant.vtp": 7500.0 - _sampled_circle_area(8.0, 1.5) - _sampled_circle_area(6.0, 1.5) - 144.0,
    "tiny_square.vtp": 1.0,
    "shock_band.vtp": SHOCK_SIZE * SHOCK_SIZE,
    "cylinder_layer.vtp": _ngon_area(CYL_OUTER, CYL_N) - _ngon_area(CYL_R, CYL_N),
    "airfoil_layer.vtp": abs(polygon_area(airfoil_rings()[-1])) - abs(polygon_area(airfoil_rings()[0])),
    "step_layers.vtp": 6.0 - STEP_X * STEP_Y,
    "spiky_step.vtp": 2.0 - STEP_X * STEP_Y,
    "materials.vtp": 200.0 * 100.0,
    "periodic_channel.vtp": CHANNEL_PERIOD * CHANNEL_HEIGHT,
    "periodic_sector.vtp": 0.5 * 30 * (math.sin(math.radians(1.5)))
    * (2.0 ** 2 - 1.0 ** 2),
    "ramp_layers.vtp": RAMP_LENGTH - STEP_X * STEP_Y - 0.5 * (RAMP_FOOT - STEP_X) * STEP_Y,
}

# ----------------------------------------------------------------------------------------------
# check mode
# ----------------------------------------------------------------------------------------------


def cell_lists(ca):
    out = []
    idl = vtkIdList()
    ca.InitTraversal()
    while ca.GetNextCell(idl):
        out.append([idl.GetId(k) for k in range(idl.GetNumberOfIds())])
    return out


def check_laws(name, xy, verts, lines, x2a, bsa, ara):
    """Largest deviation of (X2 up to sign, BaseSize, AspectRatio) from the law of the case."""
    def c(deg):
        return (math.cos(math.radians(deg)), math.sin(math.radians(deg)))

    laws = {
        "fig10_disk.vtp": lambda x, y: (unit(y + 80.0, x + 80.0), 2.2, 3.0 + x / 50.0),
        "rect30.vtp": lambda x, y: (c(120.0), 2.5, 4.0),
        "boundary_layer.vtp": lambda x, y: ((0.0, 1.0), 0.1 + 0.06 * y, max(1.0, 2.5 / (0.1 + 0.06 * y))),
        "holes_reentrant.vtp": lambda x, y: (c(110.0), 2.0 + 0.02 * x, 2.0),
        "tiny_square.vtp": lambda x, y: (None, 0.1, 1.0),
        "shock_band.vtp": shock_law,
        "cylinder_layer.vtp": cylinder_law,
        "fig11_domain.vtp": lambda x, y: (None, 10.0 - x / 150.0, 3.0 - x / 750.0),
        "step_layers.vtp": step_law,
        "ramp_layers.vtp": ramp_law,
        "materials.vtp": materials_law,
        "periodic_channel.vtp": channel_law,
        "periodic_sector.vtp": sector_law,
    }
    if name not in laws:
        return None
    want_x2 = {}
    if name == "fig11_domain.vtp":
        # loop points: normal of the continuous boundary piece through the point; where two pieces
        # meet with different normals (the corners (0,0) and (0,300)) the bisector of both normals
        for cell in lines:
            for pid in cell[:-1]:
                on = [nrm for d, nrm in f11_distances(*xy[pid]) if d < 1e-9]
                sx = sum(nrm[0] for nrm in on)
                sy = sum(nrm[1] for nrm in on)
                want_x2[pid] = unit(sx, sy) if len(on) > 1 else on[0]
        for v in verts:
            want_x2[v[0]] = f11_nearest_normal(*xy[v[0]])[0]
    dev = 0.0
    for i, (x, y) in enumerate(xy):
        x2, bs, ar = laws[name](x, y)
        x2 = want_x2.get(i, x2)
        got = x2a.GetTuple3(i)
        if x2 is not None:
            dot = abs(got[0] * x2[0] + got[1] * x2[1])
            dev = max(dev, abs(1.0 - dot))
        dev = max(dev, abs(bsa.GetValue(i) - bs), abs(ara.GetValue(i) - ar))
    return dev


def check_file(path):
    problems = []
    name = os.path.basename(path)
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    npts = pd.GetNumberOfPoints()
    pts = [pd.GetPoint(i) for i in range(npts)]
    xy = [(p[0], p[1]) for p in pts]
    verts = cell_lists(pd.GetVerts())
    lines = cell_lists(pd.GetLines())
    polys = cell_lists(pd.GetPolys())
    strips = pd.GetNumberOfStrips()
    print("%s: %d points, %d verts, %d lines, %d polys, %d strips" % (name, npts, len(verts), len(lines), len(polys), strips))
    if strips:
        problems.append("has strips")
    if any(p[2] != 0.0 for p in pts):
        problems.append("point with z != 0")
    used = set()
    for c in verts + lines + polys:
        used.update(c)
    if len(used) != npts:
        problems.append("%d unused points" % (npts - len(used)))
    if len(set(xy)) != npts:
        problems.append("duplicate point coordinates")

    if polys:
        kinds = sorted(set(len(c) for c in polys))
        areas = [polygon_area([xy[i] for i in c]) for c in polys]
        area = sum(areas)
        print("  cells of %s vertices; cell area min %.6g max %.6g; domain area (sum of cells) %.10g"
              % ("/".join(map(str, kinds)), min(areas), max(areas), area))
        if min(areas) <= 0.0:
            problems.append("non-positive (or clockwise) cell")
        edges = {}
        for c in polys:
            for k in range(len(c)):
                key = tuple(sorted((c[k], c[(k + 1) % len(c)])))
                edges[key] = edges.get(key, 0) + 1
        nb = sum(1 for v in edges.values() if v == 1)
        if any(v > 2 for v in edges.values()):
            problems.append("non-manifold edge")
        print("  %d edges, %d boundary edges" % (len(edges), nb))
        if name == "fig10_disk.vtp":
            ok = all(edges.get(tuple(sorted((k, (k + 1) % DISK_NB)))) == 1 for k in range(DISK_NB)) and nb == DISK_NB
            rad = [math.hypot(*xy[k]) for k in range(DISK_NB)]
            ang = [math.atan2(xy[k][1], xy[k][0]) % (2 * math.pi) for k in range(DISK_NB)]
            ok = ok and max(abs(v - DISK_R) for v in rad) < 1e-12
            ok = ok and max(abs(ang[k] - 2 * math.pi * k / DISK_NB) for k in range(1, DISK_NB)) < 1e-12
            inner = max(math.hypot(*xy[k]) for k in range(DISK_NB, npts))
            print("  boundary is the regular 240-gon: %s; max interior radius %.6g" % (ok, inner))
            if not ok:
                problems.append("disk boundary is not the 240-gon")
    else:
        loops = []
        for c in lines:
            if len(c) < 4 or c[0] != c[-1]:
                problems.append("line cell is not a closed polyline")
                continue
            loops.append([xy[i] for i in c[:-1]])
        signed = [polygon_area(lp) for lp in loops]
        area = 0.0
        for k, lp in enumerate(loops):
            depth = sum(1 for m, other in enumerate(loops) if m != k and point_in_polygon(lp[0], other))
            area += abs(signed[k]) if depth % 2 == 0 else -abs(signed[k])
        print("  loops: %d, points per loop %s, signed areas %s"
              % (len(loops), [len(lp) for lp in loops], ["%.6g" % a for a in signed]))
        print("  domain area (even-odd) %.10g" % area)
        # loops must be simple and must not cross each other
        segs = []
        for k, lp in enumerate(loops):
            for i in range(len(lp)):
                segs.append((k, i, lp[i], lp[(i + 1) % len(lp)], len(lp)))
        crossing = 0
        for a in range(len(segs)):
            ka, ia, p, q, na = segs[a]
            for b in range(a + 1, len(segs)):
                kb, ib, rr, s, _ = segs[b]
                if ka == kb and (abs(ia - ib) <= 1 or abs(ia - ib) == na - 1):
                    continue
                if segments_cross(p, q, rr, s):
                    crossing += 1
        lens = [math.hypot(s[3][0] - s[2][0], s[3][1] - s[2][1]) for s in segs]
        print("  segment length min %.6g max %.6g; crossings %d" % (min(lens), max(lens), crossing))
        if crossing:
            problems.append("self-intersecting loops")
        for v in verts:
            if len(v) != 1:
                problems.append("vertex cell with %d points" % len(v))
                continue
            p = xy[v[0]]
            if sum(1 for lp in loops if point_in_polygon(p, lp)) % 2 != 1:
                problems.append("vertex %r outside the domain" % (p,))
        if verts:
            print("  %d interior vertex cells, all inside the domain: %s"
                  % (len(verts), not any("outside" in s for s in problems)))
    exp = EXPECTED_AREA.get(name)
    if exp is not None:
        print("  expected area %.10g, difference %.3g" % (exp, area - exp))
        if abs(area - exp) > 1e-9 * max(1.0, abs(exp)):
            problems.append("area mismatch")

    pdat = pd.GetPointData()
    arrs = {}
    for nm, nc in (("X2", 3), ("BaseSize", 1), ("AspectRatio", 1), ("Metric", 9)):
        a = pdat.GetArray(nm)
        if a is None:
            problems.append("missing array " + nm)
            continue
        if a.GetNumberOfComponents() != nc or a.GetNumberOfTuples() != npts:
            problems.append("bad shape of " + nm)
            continue
        arrs[nm] = a
        rng = ", ".join("[%.6g, %.6g]" % a.GetRange(k) for k in range(nc))
        print("  %-11s %s" % (nm, rng))
    if len(arrs) == 4:
        x2a, bsa, ara, ma = arrs["X2"], arrs["BaseSize"], arrs["AspectRatio"], arrs["Metric"]
        worst = 0.0
        worst_unit = 0.0
        bad_ar = 0
        bad_bs = 0
        for i in range(npts):
            x2 = x2a.GetTuple3(i)
            bs = bsa.GetValue(i)
            ar = ara.GetValue(i)
            worst_unit = max(worst_unit, abs(math.hypot(x2[0], x2[1]) - 1.0), abs(x2[2]))
            if ar < 1.0:
                bad_ar += 1
            if not bs > 0.0:
                bad_bs += 1
                continue
            m = ma.GetTuple9(i)
            # independent of metric_tensor(): M must be symmetric, have the z row/column (0, 0, 1),
            # and satisfy M X2 = X2 / h2^2, M e1 = e1 / h1^2 with e1 = X2 rotated +90 deg
            e2 = (x2[0], x2[1])
            e1 = (-x2[1], x2[0])
            h2 = bs
            h1 = bs * ar
            scale = max(1.0, 1.0 / (h2 * h2))
            dev = [abs(m[1] - m[3]), abs(m[2]), abs(m[5]), abs(m[6]), abs(m[7]), abs(m[8] - 1.0)]
            for e, h in ((e2, h2), (e1, h1)):
                dev.append(abs(m[0] * e[0] + m[1] * e[1] - e[0] / (h * h)))
                dev.append(abs(m[3] * e[0] + m[4] * e[1] - e[1] / (h * h)))
            worst = max(worst, max(dev) / scale)
        print("  |X2| - 1 and X2_z max %.3g; AspectRatio < 1 at %d points; BaseSize <= 0 at %d points"
              % (worst_unit, bad_ar, bad_bs))
        print("  Metric vs X2/BaseSize/AspectRatio: max relative difference %.3g (%s)"
              % (worst, "OK" if worst <= 1e-9 else "MISMATCH"))
        if worst > 1e-9:
            problems.append("Metric inconsistent")
        # the arrays against the case's law, written here again from the case description
        law_dev = check_laws(name, xy, verts, lines, x2a, bsa, ara)
        if law_dev is not None:
            print("  X2/BaseSize/AspectRatio vs the case's law: max difference %.3g (%s)"
                  % (law_dev, "OK" if law_dev <= 1e-9 else "MISMATCH"))
            if law_dev > 1e-9:
                problems.append("arrays do not follow the case's law")
        if worst_unit > 1e-12:
            problems.append("X2 not unit / not in plane")
        if bad_ar or bad_bs:
            problems.append("bad AspectRatio/BaseSize")
    return problems


def write_all(outdir):
    for name, fn in CASES + SOLUTIONS:
        write(fn(), os.path.join(outdir, name))


def main(argv):
    outdir = HERE
    if "--out" in argv:
        outdir = argv[argv.index("--out") + 1]
    if "--check" not in argv:
        os.makedirs(outdir, exist_ok=True)
        write_all(outdir)
        for name, _ in CASES + SOLUTIONS:
            p = os.path.join(outdir, name)
            print("wrote %s (%d bytes)" % (p, os.path.getsize(p)))
        return 0
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        write_all(tmp)
        for name, _ in CASES + SOLUTIONS:
            path = os.path.join(outdir, name)
            if not os.path.exists(path):
                print("%s: MISSING" % name)
                failures += 1
                continue
            problems = check_solution(path) if (name, _) in SOLUTIONS else check_file(path)
            with open(path, "rb") as f1, open(os.path.join(tmp, name), "rb") as f2:
                same = f1.read() == f2.read()
            print("  file identical to a fresh regeneration: %s" % same)
            if not same:
                problems.append("not reproducible")
            print("  => %s" % ("OK" if not problems else "PROBLEMS: " + "; ".join(problems)))
            failures += bool(problems)
    print("%d of %d files with problems" % (failures, len(CASES) + len(SOLUTIONS)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
