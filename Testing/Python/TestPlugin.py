"""pvbatch test of the AnisotropicQuadMesher ParaView plugin: the "Rectangle Packing" filter.

Usage:
    pvbatch --no-mpi --dr TestPlugin.py <plugin .so> <fig10_disk.vtp>

The case is a disk of radius 50 (in a plane z = constant) with point arrays X2 (unit minor axis,
3 components), BaseSize, AspectRatio and Metric (9-component tensor). The filter runs three times
on it, each time on a fresh proxy:
  1. MetricMode = Direction/Size/Aspect with X2, BaseSize and AspectRatio,
  2. MetricMode = Tensor with Metric,
  3. the defaults, no property touched (Uniform mode, automatic size).
and each output is checked:
  - more than 50 nodes (vertex cells), and a node count within [0.8, 1.4] of the predicted count
    (the one the filter reports in its field data "PackingStatistics" when it reports one, else
    the integral of sqrt(det M)/4 over the input computed here; when both exist they must agree
    within a factor 2);
  - every node inside the disk of radius 50 (+1e-6);
  - point arrays "Kind", "Size" and "AspectRatio" present and sane (Kind in {0, 1, 2} with both
    boundary and interior nodes, boundary nodes on the circle, Size > 0, AspectRatio >= 1);
  - the packed cells follow the requested metric: the median over the nodes of Size / (2 h) and
    AspectRatio / a, with h and a read from the metric at the nearest input point, lie within
    [0.75, 1.33] (cells are packed at twice the final size).
Then the Anisotropic Quad Mesher and Quad Mesh Quality filters run once each, and the Gmsh writer
proxy: the writer factory offers "Gmsh MSH 4.1 (*.msh)" for the mesh and SaveData writes it.
Exits with status 1 and a message per failed check on any failure, 2 on bad arguments.
"""
import math
import os
import re
import sys
import tempfile

from paraview.simple import *  # noqa: F401,F403  (LoadPlugin, XMLPolyDataReader, ...)
from paraview import servermanager

from aqmchecks import FAILURES, check

DISK_RADIUS = 50.0
MIN_NODES = 50
COUNT_RANGE = (0.8, 1.4)
MEDIAN_RANGE = (0.75, 1.33)


# ----------------------------------------------------------------------------------------------
# The metric the filter is asked for, evaluated at the input points (final sizes, not packed).
# A metric is (xx, xy, yy): M = sum_i e_i e_i^T / h_i^2.
def metric_from_direction(x2, h, a):
    n = math.hypot(x2[0], x2[1])
    e2 = (x2[0] / n, x2[1] / n) if n > 0 else (1.0, 0.0)
    e1 = (-e2[1], e2[0])
    l2 = 1.0 / (h * h)            # along X2: the base size h (short side)
    l1 = 1.0 / ((h * a) * (h * a))  # across: h times the aspect ratio
    return (l2 * e2[0] * e2[0] + l1 * e1[0] * e1[0],
            l2 * e2[0] * e2[1] + l1 * e1[0] * e1[1],
            l2 * e2[1] * e2[1] + l1 * e1[1] * e1[1])


def metric_from_tensor(t):
    if len(t) == 9:
        return (t[0], 0.5 * (t[1] + t[3]), t[4])
    return (t[0], t[3], t[1])  # VTK's symmetric order XX YY ZZ XY YZ XZ


def short_size_and_aspect(m):
    """(h_short, aspect) of a 2x2 SPD metric."""
    xx, xy, yy = m
    mean = 0.5 * (xx + yy)
    dev = math.sqrt(0.25 * (xx - yy) ** 2 + xy * xy)
    lmax, lmin = mean + dev, mean - dev
    if lmin <= 0:
        return float("nan"), float("nan")
    return 1.0 / math.sqrt(lmax), math.sqrt(lmax / lmin)


def input_metrics(data, mode):
    pd = data.GetPointData()
    n = data.GetNumberOfPoints()
    if mode == "dsa":
        x2, hs, ars = pd.GetArray("X2"), pd.GetArray("BaseSize"), pd.GetArray("AspectRatio")
        return [metric_from_direction(x2.GetTuple3(i), hs.GetTuple1(i), ars.GetTuple1(i))
                for i in range(n)]
    if mode == "tensor":
        t = pd.GetArray("Metric")
        return [metric_from_tensor(t.GetTuple(i)) for i in range(n)]
    # uniform, defaults: UniformSize 0 = 1/30 of the bounding-box diagonal, aspect ratio 1.
    b = data.GetBounds()
    h = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) / 30.0
    return [(1.0 / (h * h), 0.0, 1.0 / (h * h))] * n


def predicted_count(data, metrics):
    """Integral of sqrt(det M)/4 (the packing metric M/4) over the domain."""
    density = [math.sqrt(max(m[0] * m[2] - m[1] * m[1], 0.0)) / 4.0 for m in metrics]
    polys = data.GetPolys()
    if polys.GetNumberOfCells() > 0:
        # (a) a background mesh: integrate the linear interpolant over its polygons (fans).
        from vtkmodules.vtkCommonCore import vtkIdList
        ids = vtkIdList()
        total = 0.0
        area = 0.0
        polys.InitTraversal()
        while polys.GetNextCell(ids):
            p = [data.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())]
            d = [density[ids.GetId(k)] for k in range(ids.GetNumberOfIds())]
            for k in range(1, len(p) - 1):
                ux, uy = p[k][0] - p[0][0], p[k][1] - p[0][1]
                vx, vy = p[k + 1][0] - p[0][0], p[k + 1][1] - p[0][1]
                tri = 0.5 * abs(ux * vy - uy * vx)
                area += tri
                total += tri * (d[0] + d[k] + d[k + 1]) / 3.0
        return total, area
    # (b) boundary polylines (+ samples): no interior mesh, integrate over the disk with the
    # density of the nearest sample (a rough stand-in for the filter's Laplacian smoothing).
    from vtkmodules.vtkCommonDataModel import vtkPointLocator
    loc = vtkPointLocator()
    loc.SetDataSet(data)
    loc.BuildLocator()
    b = data.GetBounds()
    cx, cy, z = 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), b[4]
    nr, nt = 100, 256
    total = 0.0
    for i in range(nr):
        r = DISK_RADIUS * (i + 0.5) / nr
        ring = 0.0
        for j in range(nt):
            t = 2.0 * math.pi * (j + 0.5) / nt
            ring += density[loc.FindClosestPoint(cx + r * math.cos(t), cy + r * math.sin(t), z)]
        total += ring / nt * 2.0 * math.pi * r * (DISK_RADIUS / nr)
    return total, math.pi * DISK_RADIUS ** 2


def reported_prediction(output):
    """The predicted node count the filter reports in its field data, or None.

    Understood layouts, in this order: a numeric field array whose name contains "predict"
    (e.g. "PredictedNodeCount"); a numeric "PackingStatistics" with a component whose name
    contains "predict"; a string "PackingStatistics" (JSON or key=value text) with a key
    containing "predict" (e.g. "PredictedCount")."""
    fd = output.GetFieldData()
    for k in range(fd.GetNumberOfArrays()):
        arr = fd.GetArray(k)  # numeric arrays only
        if arr is not None and arr.GetName() and "predict" in arr.GetName().lower() \
                and arr.GetNumberOfTuples() > 0:
            return arr.GetComponent(0, 0)
    stats = fd.GetAbstractArray("PackingStatistics")
    if stats is None:
        return None
    if stats.IsA("vtkDataArray"):
        for c in range(stats.GetNumberOfComponents()):
            name = stats.GetComponentName(c)
            if name and "predict" in name.lower() and stats.GetNumberOfTuples() > 0:
                return stats.GetComponent(0, c)
    elif stats.IsA("vtkStringArray"):
        number = r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)"
        for k in range(stats.GetNumberOfValues()):
            match = re.search(r"predict\w*\"?\s*[:=]\s*" + number, stats.GetValue(k), re.I)
            if match:
                return float(match.group(1))
    return None


def node_ids(output):
    """Point ids of the vertex cells (the nodes)."""
    from vtkmodules.vtkCommonCore import vtkIdList
    ids = vtkIdList()
    nodes = []
    verts = output.GetVerts()
    verts.InitTraversal()
    while verts.GetNextCell(ids):
        nodes.extend(ids.GetId(k) for k in range(ids.GetNumberOfIds()))
    return verts.GetNumberOfCells(), nodes


def median(values):
    v = sorted(x for x in values if not math.isnan(x))
    if not v:
        return float("nan")
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


# ----------------------------------------------------------------------------------------------
def check_case(name, proxy, data, mode, size_scale=1.0):
    print("\n=== %s ===" % name)
    proxy.UpdatePipeline()
    output = servermanager.Fetch(proxy)
    if not check(output is not None and output.GetNumberOfPoints() > 0,
                 "%s: non-empty output (an empty one means vtkRectanglePacking reported an "
                 "error, see above)" % name):
        return

    metrics = input_metrics(data, mode)
    if size_scale != 1.0:
        metrics = [tuple(c / (size_scale * size_scale) for c in m) for m in metrics]
    mine, area = predicted_count(data, metrics)
    reported = reported_prediction(output)
    count, nodes = node_ids(output)
    print("  nodes %d, predicted: here %.1f (domain area %.1f), by the filter %s"
          % (count, mine, area, "%.1f" % reported if reported is not None else "(none)"))

    check(count > MIN_NODES, "%s: %d nodes > %d" % (name, count, MIN_NODES))
    prediction = reported if reported is not None and reported > 0 else mine
    ratio = count / prediction if prediction > 0 else float("inf")
    check(COUNT_RANGE[0] <= ratio <= COUNT_RANGE[1],
          "%s: nodes / predicted = %d / %.1f = %.3f in [%.1f, %.1f] (prediction %s)"
          % (name, count, prediction, ratio, COUNT_RANGE[0], COUNT_RANGE[1],
             "reported by the filter" if prediction is reported else "computed by the test"))
    if reported is not None:
        check(0.5 <= reported / mine <= 2.0,
              "%s: the filter's prediction %.1f agrees with the test's %.1f within a factor 2"
              % (name, reported, mine))

    # Every node inside the disk.
    b = data.GetBounds()
    cx, cy = 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3])
    radii = []
    for i in nodes:
        x, y, _ = output.GetPoint(i)
        radii.append(math.hypot(x - cx, y - cy))
    outside = [r for r in radii if r > DISK_RADIUS + 1e-6]
    check(not outside, "%s: every node inside the disk of radius %g (%d outside, max radius %.6f)"
          % (name, DISK_RADIUS, len(outside), max(radii) if radii else 0.0))

    # Point arrays.
    pd = output.GetPointData()
    arrays = {n: pd.GetArray(n) for n in ("Kind", "Size", "AspectRatio")}
    for n, arr in arrays.items():
        check(arr is not None and arr.GetNumberOfTuples() == output.GetNumberOfPoints(),
              "%s: point array %s present" % (name, n))
    if any(arr is None for arr in arrays.values()) or not nodes:
        return
    kinds = [int(round(arrays["Kind"].GetTuple1(i))) for i in nodes]
    sizes = [arrays["Size"].GetTuple1(i) for i in nodes]
    aspects = [arrays["AspectRatio"].GetTuple1(i) for i in nodes]
    check(set(kinds) <= {0, 1, 2}, "%s: Kind in {0, 1, 2} (found %s)" % (name, sorted(set(kinds))))
    check(1 in kinds and 2 in kinds, "%s: boundary and interior nodes (%d boundary, %d interior)"
          % (name, kinds.count(1), kinds.count(2)))
    on_circle = [r for r, k in zip(radii, kinds) if k in (0, 1)]
    check(all(r > DISK_RADIUS * 0.99 for r in on_circle),
          "%s: boundary nodes on the circle (min radius %.3f)"
          % (name, min(on_circle) if on_circle else float("nan")))
    check(all(s > 0 for s in sizes), "%s: Size > 0 (min %.4g)" % (name, min(sizes)))
    check(all(a >= 1 - 1e-6 for a in aspects),
          "%s: AspectRatio >= 1 (min %.6f)" % (name, min(aspects)))

    # The cells follow the requested metric (packed at twice the final size).
    from vtkmodules.vtkCommonDataModel import vtkPointLocator
    loc = vtkPointLocator()
    loc.SetDataSet(data)
    loc.BuildLocator()
    size_ratios, aspect_ratios = [], []
    for i, s, a in zip(nodes, sizes, aspects):
        h, asp = short_size_and_aspect(metrics[loc.FindClosestPoint(output.GetPoint(i))])
        size_ratios.append(s / (2.0 * h))
        aspect_ratios.append(a / asp)
    ms, ma = median(size_ratios), median(aspect_ratios)
    check(MEDIAN_RANGE[0] <= ms <= MEDIAN_RANGE[1],
          "%s: median Size / (2 h) = %.3f in [%.2f, %.2f]" % (name, ms, *MEDIAN_RANGE))
    check(MEDIAN_RANGE[0] <= ma <= MEDIAN_RANGE[1],
          "%s: median AspectRatio / requested = %.3f in [%.2f, %.2f]" % (name, ma, *MEDIAN_RANGE))


def check_gmsh_writer(mesher, mesh):
    """File > Save Data offers "Gmsh MSH 4.1 (*.msh)" for the mesh, and SaveData writes it."""
    print("\n=== Gmsh writer ===")
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetWriterFactory()
    types = factory.GetSupportedFileTypes(mesher.SMProxy, 0)
    check("Gmsh MSH 4.1" in types and "*.msh" in types,
          "the writer factory offers Gmsh MSH 4.1 (*.msh) for the mesh")
    directory = tempfile.mkdtemp(prefix="aqm_plugin_")
    path = os.path.join(directory, "mesh.msh")
    try:
        SaveData(path, proxy=mesher)
        text = open(path).read() if os.path.isfile(path) else ""
    finally:
        for f in os.listdir(directory):
            os.remove(os.path.join(directory, f))
        os.rmdir(directory)
    check(text.startswith("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n"),
          "SaveData(.msh) wrote an MSH 4.1 file")
    quads = re.search(r"\n2 1 3 (\d+)\n", text)
    check(quads is not None and int(quads.group(1)) == mesh.GetNumberOfCells()
          and '1 1 "boundary_1"' in text and '2 1 "domain"' in text,
          "the file has the mesh's %d quads on the domain and a boundary group (%s)"
          % (mesh.GetNumberOfCells(), quads.group(1) if quads else "no quad block"))


def main(argv):
    if len(argv) != 3:
        print("usage: pvbatch %s <plugin .so> <fig10_disk.vtp>" % os.path.basename(argv[0]))
        return 2
    plugin_path, data_path = argv[1], argv[2]
    for path, what in ((plugin_path, "plugin"), (data_path, "data file")):
        if not os.path.isfile(path):
            print("FAIL: %s %s not found" % (what, path))
            return 1

    try:
        LoadPlugin(plugin_path, ns=globals())
    except RuntimeError as e:
        print("FAIL: cannot load the plugin %s: %s" % (plugin_path, e))
        return 1
    if not check("RectanglePacking" in globals(),
                 "the plugin defines the filter RectanglePacking (label \"Rectangle Packing\")"):
        return 1
    RectanglePacking = globals()["RectanglePacking"]

    reader = XMLPolyDataReader(FileName=[data_path])
    reader.UpdatePipeline()
    data = servermanager.Fetch(reader)
    pd = data.GetPointData()
    missing = [n for n in ("X2", "BaseSize", "AspectRatio", "Metric") if pd.GetArray(n) is None]
    if not check(not missing, "input %s has point arrays X2, BaseSize, AspectRatio, Metric%s"
                 % (data_path, " (missing %s)" % ", ".join(missing) if missing else "")):
        return 1
    b = data.GetBounds()
    print("input: %d points, %d cells, bounds %s" % (data.GetNumberOfPoints(),
                                                      data.GetNumberOfCells(), b))
    check(abs(0.5 * (b[1] - b[0]) - DISK_RADIUS) < 0.01 * DISK_RADIUS
          and abs(0.5 * (b[3] - b[2]) - DISK_RADIUS) < 0.01 * DISK_RADIUS,
          "input is a disk of radius %g (bounds)" % DISK_RADIUS)

    # 1. Direction/Size/Aspect with the three arrays.
    dsa = RectanglePacking(Input=reader)
    dsa.MetricMode = "Direction/Size/Aspect"
    dsa.DirectionArray = "X2"
    dsa.SizeArray = "BaseSize"
    dsa.AspectRatioArray = "AspectRatio"
    check_case("Direction/Size/Aspect", dsa, data, "dsa")

    # 2. Tensor with the 9-component Metric.
    tensor = RectanglePacking(Input=reader)
    tensor.MetricMode = "Tensor"
    tensor.TensorArray = "Metric"
    check_case("Tensor", tensor, data, "tensor")

    # 3. Defaults: Uniform, automatic size (1/30 of the diagonal), aspect ratio 1.
    uniform = RectanglePacking(Input=reader)
    check(uniform.MetricMode == "Uniform", "default MetricMode is Uniform (got %s)"
          % uniform.MetricMode)
    check_case("Uniform (defaults)", uniform, data, "uniform")

    # 4. The mesher: all-quad output, valid, with its quality summary; and the quality filter.
    if check("AnisotropicQuadMesher" in globals() and "QuadMeshQuality" in globals(),
             "the plugin defines AnisotropicQuadMesher and QuadMeshQuality"):
        mesher = globals()["AnisotropicQuadMesher"](Input=reader)
        mesher.MetricMode = "Direction/Size/Aspect"
        mesher.DirectionArray = "X2"
        mesher.SizeArray = "BaseSize"
        mesher.AspectRatioArray = "AspectRatio"
        mesher.UpdatePipeline()
        mesh = servermanager.Fetch(mesher)
        types = set(mesh.GetCellType(i) for i in range(mesh.GetNumberOfCells()))
        check(mesh.GetNumberOfCells() > 200 and types == {9},
              "mesher: %d cells, all VTK_QUAD (types %s)" % (mesh.GetNumberOfCells(), sorted(types)))
        validity = mesh.GetFieldData().GetAbstractArray("MeshValidity")
        check(validity is not None and " 0 not strictly convex" in validity.GetValue(0),
              "mesher: validity summary present and clean")
        packed = servermanager.Fetch(mesher, idx=1)
        check(packed.GetNumberOfVerts() > 50, "mesher: packed cells on port 1 (%d nodes)"
              % packed.GetNumberOfVerts())
        quality = globals()["QuadMeshQuality"](Input=mesher)
        quality.TensorArray = "Metric"
        quality.UpdatePipeline()
        measured = servermanager.Fetch(quality)
        summary = measured.GetFieldData().GetAbstractArray("MeshQuality")
        check(summary is not None and '"EdgesInBand"' in summary.GetValue(0),
              "quality filter: summary %s" % (summary.GetValue(0)[:80] if summary else None))
        check(measured.GetCellData().GetArray("MetricScaledJacobian") is not None,
              "quality filter: per-cell scaled Jacobian")
        check_gmsh_writer(mesher, mesh)
        # Regions: the panel lists the input's cell arrays of one component, "(none)" first.
        materials = XMLPolyDataReader(
            FileName=[os.path.join(os.path.dirname(data_path), "materials.vtp")])
        materials.UpdatePipeline()
        regions = globals()["AnisotropicQuadMesher"](Input=materials)
        listed = list(regions.GetProperty("RegionArray").Available)
        check(regions.RegionArray == "(none)" and listed == ["(none)", "Region"],
              "Region Array: '(none)' by default, the choices %s" % listed)
        regions.RegionArray = "Region"
        regions.UpdatePipeline()
        labels = servermanager.Fetch(regions).GetCellData().GetArray("Region")
        check(labels is not None and labels.GetRange() == (1.0, 4.0),
              "Region Array: the mesh's Region labels %s" % ((labels.GetRange() if labels else None),))
        # Periodic boundaries: (0, 0) by default; the channel's outlet paired with its inlet.
        channel = XMLPolyDataReader(
            FileName=[os.path.join(os.path.dirname(data_path), "periodic_channel.vtp")])
        periodic = globals()["AnisotropicQuadMesher"](Input=channel)
        default = (list(periodic.PeriodicTranslation1) + list(periodic.PeriodicTranslation2) +
                   list(periodic.PeriodicRotation))
        periodic.MetricMode = "Direction/Size/Aspect"
        periodic.DirectionArray = "X2"
        periodic.SizeArray = "BaseSize"
        periodic.AspectRatioArray = "AspectRatio"
        periodic.PeriodicTranslation1 = [100.0, 0.0]
        periodic.UpdatePipeline()
        sources = servermanager.Fetch(periodic).GetPointData().GetArray("PeriodicSource")
        paired = sum(sources.GetValue(i) >= 0 for i in range(sources.GetNumberOfTuples())) \
            if sources else 0
        check(default == [0.0] * 7 and paired >= 3,
              "Periodic Translation: default %s, %d points paired" % (default, paired))

    # 5. Mesh adaptation: the metric from the bundled front's Hessian, meshed in Tensor mode.
    if check("MetricFromHessian" in globals(), "the plugin defines MetricFromHessian"):
        front = XMLPolyDataReader(
            FileName=[os.path.join(os.path.dirname(data_path), "front_solution.vtp")])
        hessian = globals()["MetricFromHessian"](Input=front)
        hessian.SolutionArrays = ["u"]
        hessian.TargetElements = 600
        adapted = globals()["AnisotropicQuadMesher"](Input=hessian)
        adapted.MetricMode = "Tensor"
        adapted.TensorArray = "Metric"
        adapted.UpdatePipeline()
        mesh = servermanager.Fetch(adapted)
        validity = mesh.GetFieldData().GetAbstractArray("MeshValidity")
        check(480 <= mesh.GetNumberOfCells() <= 750,
              "adapted mesh: %d quads for 600 asked" % mesh.GetNumberOfCells())
        check(validity is not None and " 0 not strictly convex" in validity.GetValue(0),
              "adapted mesh: valid")
        summary = servermanager.Fetch(hessian).GetFieldData().GetAbstractArray("HessianMetric")
        check(summary is not None and '"TargetReached": true' in summary.GetValue(0),
              "metric from Hessian: summary %s" % (summary.GetValue(0)[:80] if summary else None))
        # None checked (the panel's default): the active scalars, u, alone; the hidden
        # single-array property of earlier versions still works.
        byDefault = globals()["MetricFromHessian"](Input=front, TargetElements=600)
        byDefault.UpdatePipeline()
        summary = servermanager.Fetch(byDefault).GetFieldData().GetAbstractArray("HessianMetric")
        check(len(byDefault.SolutionArrays) == 0 and summary is not None
              and '"Fields": 1' in summary.GetValue(0),
              "metric from Hessian: no array checked by default, the active scalars taken")
        single = globals()["MetricFromHessian"](Input=front, SolutionArray="v", TargetElements=600)
        single.UpdatePipeline()

        def hessian_xx(proxy, x, y):
            data = servermanager.Fetch(proxy)
            pts = data.GetPoints()
            best = min(range(data.GetNumberOfPoints()),
                       key=lambda i: (pts.GetPoint(i)[0] - x) ** 2 + (pts.GetPoint(i)[1] - y) ** 2)
            return abs(data.GetPointData().GetArray("Hessian").GetTuple(best)[0])
        # On v's front (x = 0.5 + 0.15 sin 2 pi y), far from u's: v's Hessian, not u's.
        on_v = (0.5 + 0.15 * math.sin(2 * math.pi * 0.1), 0.1)
        check(hessian_xx(single, *on_v) > 5 * hessian_xx(byDefault, *on_v),
              "metric from Hessian: SolutionArray='v' as before (|H_xx| %.3g there, u's %.3g)"
              % (hessian_xx(single, *on_v), hessian_xx(byDefault, *on_v)))
        # Two fields, the crossing fronts u and v checked in the list.
        hessian.SolutionArrays = ["u", "v"]
        adapted.UpdatePipeline()
        summary = servermanager.Fetch(hessian).GetFieldData().GetAbstractArray("HessianMetric")
        check(summary is not None and '"Fields": 2' in summary.GetValue(0)
              and '"TargetReached": true' in summary.GetValue(0),
              "metric from two fields: summary %s" % (summary.GetValue(0)[:120] if summary else None))
        mesh = servermanager.Fetch(adapted)
        validity = mesh.GetFieldData().GetAbstractArray("MeshValidity")
        check(480 <= mesh.GetNumberOfCells() <= 750 and validity is not None
              and " 0 not strictly convex" in validity.GetValue(0),
              "adapted mesh of two fields: %d quads for 600 asked, valid" % mesh.GetNumberOfCells())

    print()
    if FAILURES:
        print("TestPlugin: %d check(s) FAILED:" % len(FAILURES))
        for f in FAILURES:
            print("  - " + f)
        return 1
    print("TestPlugin: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
