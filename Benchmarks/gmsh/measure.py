"""Measure one 2D mesh with the plugin's QuadMeshQuality filter against a case's analytic metric.

    pvpython --no-mpi Benchmarks/gmsh/measure.py PLUGIN.so MESH(.vtk|.vtu|.vtp) CASE [--own-metric]

Reads the mesh (Gmsh's legacy .vtk, or aqmesh's .vtu), keeps only its quads and triangles (Gmsh
also writes line and vertex cells) and the points they use, sets the point tensor array "Metric"
(9 components, row-major, M_zz = 1) from the law of CASE in laws.py at every point, applies
QuadMeshQuality (TensorArray "Metric") and prints one line of JSON on stdout: the filter's
"MeshQuality" summary plus "MeshValidity" (its text) and "MetricSource".

Both meshers are measured against the same analytic law.  With --own-metric, a "Metric" array
already in the file (aqmesh writes the metric it interpolated) is used instead; in both cases the
largest relative difference between the file's array, if any, and the law is reported as
"OwnMetricVsLaw".
"""

import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import laws  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import LoadPlugin, TrivialProducer  # noqa: E402,F401
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import VTK_QUAD, VTK_TRIANGLE, vtkUnstructuredGrid  # noqa: E402
from vtkmodules.vtkIOLegacy import vtkDataSetReader  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLGenericDataObjectReader  # noqa: E402


def read(path):
    r = vtkDataSetReader() if path.endswith(".vtk") else vtkXMLGenericDataObjectReader()
    r.SetFileName(path)
    r.Update()
    data = r.GetOutputDataObject(0)
    if data is None or data.GetNumberOfPoints() == 0:
        raise SystemExit("cannot read a mesh from " + path)
    return data


def surface_cells(data):
    """A vtkUnstructuredGrid of the quads and triangles of data, unused points dropped."""
    out = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    new_id = {}
    old_ids = []
    cells = []
    ids = vtkIdList()
    dropped = {}
    for c in range(data.GetNumberOfCells()):
        t = data.GetCellType(c)
        if t not in (VTK_QUAD, VTK_TRIANGLE):
            dropped[t] = dropped.get(t, 0) + 1
            continue
        data.GetCellPoints(c, ids)
        conn = []
        for k in range(ids.GetNumberOfIds()):
            pid = ids.GetId(k)
            if pid not in new_id:
                new_id[pid] = len(old_ids)
                old_ids.append(pid)
                pts.InsertNextPoint(data.GetPoint(pid))
            conn.append(new_id[pid])
        cells.append((t, conn))
    out.SetPoints(pts)
    out.Allocate(len(cells))
    for t, conn in cells:
        lst = vtkIdList()
        for pid in conn:
            lst.InsertNextId(pid)
        out.InsertNextCell(t, lst)
    return out, old_ids, dropped


def main(argv):
    own = "--own-metric" in argv
    args = [a for a in argv if not a.startswith("--")]
    if len(args) != 3:
        raise SystemExit(__doc__)
    plugin, path, case = args
    LoadPlugin(plugin, ns=globals())
    data = read(path)
    grid, old_ids, dropped = surface_cells(data)

    law = laws.tensor_function(case)
    file_metric = data.GetPointData().GetArray("Metric")
    metric = vtkDoubleArray()
    metric.SetName("Metric")
    metric.SetNumberOfComponents(9)
    metric.SetNumberOfTuples(grid.GetNumberOfPoints())
    worst = None
    for i in range(grid.GetNumberOfPoints()):
        x, y, _ = grid.GetPoint(i)
        m11, m12, m22 = law(x, y)
        if file_metric is not None and file_metric.GetNumberOfComponents() == 9:
            t = file_metric.GetTuple9(old_ids[i])
            dev = max(abs(t[0] - m11), abs(t[1] - m12), abs(t[4] - m22)) / max(m11, m22)
            worst = dev if worst is None else max(worst, dev)
            if own:
                m11, m12, m22 = t[0], t[1], t[4]
        metric.SetTuple9(i, m11, m12, 0.0, m12, m22, 0.0, 0.0, 0.0, 1.0)
    grid.GetPointData().AddArray(metric)
    if own and file_metric is None:
        raise SystemExit("--own-metric: %s has no 9-component Metric array" % path)

    source = TrivialProducer()
    source.GetClientSideObject().SetOutput(grid)
    quality = QuadMeshQuality(Input=source, TensorArray="Metric")  # noqa: F821 (from the plugin)
    quality.UpdatePipeline()
    result = servermanager.Fetch(quality)
    fd = result.GetFieldData()
    if fd.GetAbstractArray("MeshQuality") is None:
        raise SystemExit("QuadMeshQuality gave no MeshQuality for " + path)
    summary = json.loads(fd.GetAbstractArray("MeshQuality").GetValue(0))
    summary["MeshValidity"] = fd.GetAbstractArray("MeshValidity").GetValue(0)
    summary["MetricSource"] = "file" if own else "law"
    summary["OwnMetricVsLaw"] = worst
    summary["DroppedCells"] = {str(k): v for k, v in sorted(dropped.items())}
    print(json.dumps(summary))


if __name__ == "__main__":
    main(sys.argv[1:])
