"""The module from Python (Debian's /usr/bin/python3 with the vtkmodules of the VTK it was built
against: ParaView's, or the standalone VTK's python3-vtk9): mesh the Figure 10 case and check the mesh: every cell a quad, the validity check clean, the quality summary within
the bounds the C++ tests use; write it with vtkGmshMeshWriter; mesh the bundled front from its
solution's Hessian (vtkHessianMetric); mesh the materials case's regions.

Usage: python3 TestPython.py DATA_DIR   (with <build>/lib/python3/dist-packages on PYTHONPATH)
"""
import json
import math
import os
import sys
import tempfile

import aqm
import vtkmodules
from vtkmodules.vtkCommonCore import vtkVersion
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from aqmchecks import check, summary

VTK_QUAD = 9


def check_boundary_loop(mesh, mode):
    loop = mesh.GetPointData().GetArray("BoundaryLoop")
    labels = [int(loop.GetValue(i)) for i in range(mesh.GetNumberOfPoints())] if loop else []
    uses = {}
    for c in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(c).GetPointIds()
        m = ids.GetNumberOfIds()
        for k in range(m):
            e = tuple(sorted((ids.GetId(k), ids.GetId((k + 1) % m))))
            uses[e] = uses.get(e, 0) + 1
    boundary = set(p for e, u in uses.items() if u == 1 for p in e)
    # (on the input's polygon of the circle: within its sagitta, 0.004, inside)
    on_circle = all(49.99 < math.hypot(*mesh.GetPoint(i)[:2]) < 50.0 + 1e-9
                    for i, label in enumerate(labels) if label == 1)
    check(len(labels) == mesh.GetNumberOfPoints() and set(labels) == {0, 1} and
          set(i for i, label in enumerate(labels) if label == 1) == boundary and on_circle,
          "%s: BoundaryLoop is 1 on the %d boundary points, all on the circle, 0 inside"
          % (mode, len(boundary)))
    # The circle has no corners: one boundary curve, the same points.
    curve = mesh.GetPointData().GetArray("BoundaryCurve")
    curves = [int(curve.GetValue(i)) for i in range(mesh.GetNumberOfPoints())] if curve else []
    check(curves == labels, "%s: BoundaryCurve is 1 on the circle (no corners), 0 inside" % mode)


def direction_mesher(path):
    """A reader of the bundled case at `path` and a mesher on it, with its direction, size and
    aspect ratio arrays."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    mesher = aqm.vtkAnisotropicQuadMesher()
    mesher.SetInputConnection(reader.GetOutputPort())
    mesher.SetMetricMode(mesher.DIRECTION_SIZE_ASPECT)
    mesher.SetDirectionArray("X2")
    mesher.SetSizeArray("BaseSize")
    mesher.SetAspectRatioArray("AspectRatio")
    return reader, mesher


def check_boundary_curves(data_dir):
    """The holes case's "BoundaryCurves" summary: twelve curves (the L's six sides from its lowest
    corner (0, 0), counter-clockwise; the holes by decreasing area, the square's four sides), each
    one's edges those whose first point carries its number in BoundaryCurve, its ends those of
    that run of edges."""
    reader, mesher = direction_mesher(data_dir + "/holes_reentrant.vtp")
    mesher.Update()
    mesh = mesher.GetOutput()
    curves = json.loads(mesh.GetFieldData().GetAbstractArray("BoundaryCurves").GetValue(0))
    labels = mesh.GetPointData().GetArray("BoundaryCurve")
    counted = {}
    for i in range(mesh.GetNumberOfPoints()):
        if labels.GetValue(i) > 0:
            counted[labels.GetValue(i)] = counted.get(labels.GetValue(i), 0) + 1
    near = lambda p, q: math.hypot(p[0] - q[0], p[1] - q[1]) < 1e-9
    sides = [((0, 0), (100, 0)), ((100, 0), (100, 50)), ((100, 50), (50, 50)),
             ((50, 50), (50, 100)), ((50, 100), (0, 100)), ((0, 100), (0, 0))]
    check(len(curves) == 12 and [c["Curve"] for c in curves] == list(range(1, 13)) and
          [c["Loop"] for c in curves] == [1] * 6 + [2] + [3] * 4 + [4],
          "BoundaryCurves: 12 curves, the L's 6 on loop 1, then the holes' (%s)"
          % [c["Loop"] for c in curves])
    check(all(near(c["From"], s[0]) and near(c["To"], s[1]) for c, s in zip(curves, sides)),
          "BoundaryCurves: the L's sides from (0, 0) counter-clockwise: %s"
          % [(c["From"], c["To"]) for c in curves[:6]])
    check(all(counted.get(c["Curve"]) == c["Edges"] for c in curves) and
          near(curves[6]["From"], curves[6]["To"]) and near(curves[11]["From"], curves[11]["To"]),
          "BoundaryCurves: each curve's edges as BoundaryCurve counts them, the round holes closed")


def check_regions(data_dir):
    """The materials case with SetRegionArray from Python: every cell a quad with a label of the
    input, each of the four regions meshed, the validity check clean."""
    reader, mesher = direction_mesher(data_dir + "/materials.vtp")
    mesher.SetRegionArray("Region")
    mesher.Update()
    mesh = mesher.GetOutput()
    region = mesh.GetCellData().GetArray("Region")
    cells = {}
    for c in range(mesh.GetNumberOfCells() if region else 0):
        cells[region.GetValue(c)] = cells.get(region.GetValue(c), 0) + 1
    validity = mesh.GetFieldData().GetAbstractArray("MeshValidity").GetValue(0)
    check(mesher.GetRegionArray() == "Region" and sorted(cells) == [1, 2, 3, 4] and
          sum(cells.values()) == mesh.GetNumberOfCells() and " 0 non-manifold edges" in validity,
          "regions from Python: cells per region %s, %s" % (sorted(cells.items()), validity))


def check_periodic(data_dir):
    """The wavy channel with SetPeriodicTranslation1 from Python: every point on the outlet
    (x = 100) has as PeriodicSource the inlet's point 100 to its left, every other point -1."""
    reader, mesher = direction_mesher(data_dir + "/periodic_channel.vtp")
    mesher.SetPeriodicTranslation1(100.0, 0.0)
    mesher.Update()
    mesh = mesher.GetOutput()
    source = mesh.GetPointData().GetArray("PeriodicSource")
    paired = wrong = 0
    for p in range(mesh.GetNumberOfPoints() if source else 0):
        x, s = mesh.GetPoint(p), source.GetValue(p)
        if abs(x[0] - 100.0) <= 1e-9:
            y = mesh.GetPoint(s) if s >= 0 else (1e300, 1e300, 0)
            paired += 1
            wrong += abs(y[0]) > 1e-9 or abs(y[1] - x[1]) > 1e-9
        else:
            wrong += s != -1
    check(tuple(mesher.GetPeriodicTranslation1()) == (100.0, 0.0) and source is not None and
          paired >= 3 and wrong == 0,
          "periodic from Python: %d outlet points paired, %d wrong" % (paired, wrong))


def main(data_dir):
    print("VTK %s, vtkmodules from %s, aqm from %s" % (vtkVersion.GetVTKVersion(),
          os.path.dirname(vtkmodules.__file__), os.path.dirname(aqm.__file__)))
    reader, mesher = direction_mesher(data_dir + "/fig10_disk.vtp")
    mesher.Update()
    mesh = mesher.GetOutput()
    n = mesh.GetNumberOfCells()
    check(n > 300, "a mesh of %d cells" % n)
    check(all(mesh.GetCellType(i) == VTK_QUAD for i in range(n)), "every cell is a VTK_QUAD")
    validity = mesh.GetFieldData().GetAbstractArray("MeshValidity").GetValue(0)
    check(" 0 not strictly convex, 0 non-manifold edges, 0 misoriented edges" in validity, validity)
    quality = json.loads(mesh.GetFieldData().GetAbstractArray("MeshQuality").GetValue(0))
    check(quality["EdgesInBand"] >= 0.9, "edges in the metric band: %.3f" % quality["EdgesInBand"])
    check(quality["MetricJacobianMean"] >= 0.9, "metric scaled Jacobian mean %.3f" % quality["MetricJacobianMean"])
    check(0.85 <= quality["ElementsOverMetricArea"] <= 1.15,
          "elements over metric area %.3f" % quality["ElementsOverMetricArea"])
    check(mesher.GetPackedCells().GetNumberOfVerts() > 100, "packed cells on port 1")
    # Boundary conditions: "BoundaryLoop" marks the disk's one loop, every point of it on the
    # circle of radius 50, and nothing inside: 1 exactly on the points of the edges used by one
    # cell. The same in the quad-dominant mode (quads and triangles).
    check_boundary_loop(mesh, "all-quad")
    mesher.SetOutputMode(mesher.QUAD_DOMINANT)
    mesher.Update()
    check_boundary_loop(mesher.GetOutput(), "quad-dominant")
    mesher.SetOutputMode(mesher.ALL_QUAD)
    mesher.Update()
    mesh = mesher.GetOutput()
    # The quality filter on the mesh gives the same summary.
    measure = aqm.vtkQuadMeshQuality()
    measure.SetInputData(mesh)
    measure.Update()
    again = json.loads(measure.GetOutput().GetFieldData().GetAbstractArray("MeshQuality").GetValue(0))
    check(abs(again["EdgesInBand"] - quality["EdgesInBand"]) < 1e-9, "vtkQuadMeshQuality agrees")
    # The Gmsh writer, wrapped too.
    directory = tempfile.mkdtemp(prefix="aqm_python_")
    path = os.path.join(directory, "mesh.msh")
    writer = aqm.vtkGmshMeshWriter()
    writer.SetInputData(mesh)
    writer.SetFileName(path)
    written = writer.Write()
    text = open(path).read() if os.path.isfile(path) else ""
    if os.path.isfile(path):
        os.remove(path)
    os.rmdir(directory)
    check(written == 1 and text.startswith("$MeshFormat\n4.1 0 8\n") and
          ("\n2 1 3 %d\n" % n) in text, "vtkGmshMeshWriter writes the %d quads as MSH 4.1" % n)
    # Second-order quads from Python: 9-node cells on the same corners, one node per edge and
    # per cell added, the boundary's on the circle (within the input 240-gon's sagitta).
    linear = mesh.NewInstance()
    linear.ShallowCopy(mesh)
    mesh = linear
    mesher.SetOutputCellType(28)  # VTK_BIQUADRATIC_QUAD
    mesher.Update()
    second = mesher.GetOutput()
    edges = set()
    for c in range(n):
        ids = [mesh.GetCell(c).GetPointId(k) for k in range(4)]
        edges.update(tuple(sorted((ids[k], ids[(k + 1) % 4]))) for k in range(4))
    loop = second.GetPointData().GetArray("BoundaryLoop")
    on_circle = all(49.99 < math.hypot(*second.GetPoint(i)[:2]) < 50.0 + 1e-9
                    for i in range(mesh.GetNumberOfPoints(), second.GetNumberOfPoints())
                    if loop.GetValue(i) == 1)
    check(second.GetNumberOfCells() == n and
          all(second.GetCellType(i) == 28 for i in range(n)) and
          second.GetNumberOfPoints() == mesh.GetNumberOfPoints() + len(edges) + n and on_circle,
          "SetOutputCellType(VTK_BIQUADRATIC_QUAD): %d 9-node quads, %d points (%d corners, %d "
          "edges, %d centres), the boundary's on the circle"
          % (second.GetNumberOfCells(), second.GetNumberOfPoints(), mesh.GetNumberOfPoints(),
             len(edges), n))
    mesher.SetOutputCellType(9)
    # Bad input: a clear error and empty outputs.
    bad = aqm.vtkAnisotropicQuadMesher()
    bad.SetInputConnection(reader.GetOutputPort())
    bad.SetMetricMode(bad.TENSOR)
    bad.SetTensorArray("NoSuchArray")
    bad.GlobalWarningDisplayOff()
    bad.Update()
    check(bad.GetOutput().GetNumberOfCells() == 0, "a missing array gives an empty mesh")
    # Mesh adaptation: the metric from the bundled front's Hessian, meshed in Tensor mode.
    front = vtkXMLPolyDataReader()
    front.SetFileName(data_dir + "/front_solution.vtp")
    hessian = aqm.vtkHessianMetric()
    hessian.SetInputConnection(front.GetOutputPort())
    hessian.SetSolutionArray("u")
    hessian.SetTargetElements(600)
    adapted = aqm.vtkAnisotropicQuadMesher()
    adapted.SetInputConnection(hessian.GetOutputPort())
    adapted.SetMetricMode(adapted.TENSOR)
    adapted.SetTensorArray("Metric")
    adapted.Update()
    report = json.loads(hessian.GetOutput().GetFieldData().GetAbstractArray("HessianMetric").GetValue(0))
    m = adapted.GetOutput().GetNumberOfCells()
    validity = adapted.GetOutput().GetFieldData().GetAbstractArray("MeshValidity").GetValue(0)
    check(abs(report["Complexity"] - 600) < 0.1 and report["TargetReached"],
          "vtkHessianMetric: complexity %.2f for 600 asked" % report["Complexity"])
    check(480 <= m <= 750 and " 0 not strictly convex, 0 non-manifold edges" in validity,
          "the adapted mesh: %d quads for 600 asked, %s" % (m, validity[:60]))
    # Two fields: the crossing front v (along x = 0.5 + 0.15 sin 2 pi y) added to the list. On v's
    # front far from u's, the metric refines for v: its determinant there grows (13 times when
    # measured).
    def det_near(data, x, y):
        pts = data.GetPoints()
        best = min(range(data.GetNumberOfPoints()),
                   key=lambda i: (pts.GetPoint(i)[0] - x) ** 2 + (pts.GetPoint(i)[1] - y) ** 2)
        t = data.GetPointData().GetArray("Metric").GetTuple(best)
        return t[0] * t[4] - t[1] * t[3]
    x_on_v = 0.5 + 0.15 * math.sin(2 * math.pi * 0.1)
    alone = det_near(hessian.GetOutput(), x_on_v, 0.1)
    hessian.AddSolutionArray("v")
    adapted.Update()
    report = json.loads(hessian.GetOutput().GetFieldData().GetAbstractArray("HessianMetric").GetValue(0))
    m = adapted.GetOutput().GetNumberOfCells()
    both = det_near(hessian.GetOutput(), x_on_v, 0.1)
    check(report["Fields"] == 2 and hessian.GetNumberOfSolutionArrays() == 1
          and hessian.GetSolutionArrayName(0) == "v" and 480 <= m <= 750 and both > 5 * alone,
          "vtkHessianMetric of u and v: %d fields, %d quads, det M on v's front %.3g (u alone %.3g)"
          % (report["Fields"], m, both, alone))
    check_boundary_curves(data_dir)
    check_regions(data_dir)
    check_periodic(data_dir)
    return summary("TestPython")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
