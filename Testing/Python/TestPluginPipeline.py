"""pvbatch test of the plugin as a ParaView user drives it: the example pipeline of
Examples/paraview_pipeline.py (reader -> Metric Tensor -> Anisotropic Quad Mesher, and Tensor
Glyph of the requested ellipses), on the Figure 10 analogue.

Usage (under an X server that does not reset, e.g. xvfb-run -a -s "-screen 0 1024x768x24 -noreset"):
    pvbatch --no-mpi --dr TestPluginPipeline.py <plugin .so> <fig10_disk.vtp> <baseline dir> <out dir>

Checks, each printed as ok/FAIL:
  - the three filters exist after LoadPlugin, under their Python names;
  - Metric Tensor adds "Metric" and "MetricEllipse" (9 components) and the tensor matches the
    case's own "Metric" array (written independently by Data/make_cases.py) to 1e-9;
  - the mesh: only VTK_QUAD cells, the validity line reports no defect, and the quality summary
    meets the bounds the C++ tests assert for this case (edges in band >= 0.9, metric scaled
    Jacobian mean >= 0.9 and share above 0.5 >= 0.98, elements over metric area in [0.85, 1.15]);
  - the defaults: the mesher applied to the reader without touching a property gives a valid mesh;
  - the rendered view matches Testing/Baseline/TestPluginPipeline.png (vtkImageDifference's
    thresholded error <= 15 without shifts, as the C++ image tests); without a baseline the rendered image is
    left in <out dir> and the test fails.
Exit status 1 on any failure, 2 on bad arguments.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, SaveScreenshot
import paraview.simple as pvs
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkImagingCore import vtkImageDifference

from aqmchecks import FAILURES, check

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Examples"))
import paraview_pipeline as example  # noqa: E402

VTK_QUAD = 9
IMAGE_THRESHOLD = 15.0


def valid(validity):
    return all((", 0 " + what) in validity for what in (
        "not strictly convex", "non-manifold edges", "misoriented edges",
        "boundary nodes off the input boundary", "missing corners"))


def compare_image(view, baseline_dir, out_dir, name):
    rendered = os.path.join(out_dir, name + ".png")
    SaveScreenshot(rendered, view, ImageResolution=[600, 600])
    baseline = os.path.join(baseline_dir, name + ".png")
    if not os.path.exists(baseline):
        return check(False, "no baseline %s; the rendered image is %s" % (baseline, rendered))
    readers = []
    for path in (rendered, baseline):
        r = vtkPNGReader()
        r.SetFileName(path)
        r.Update()
        readers.append(r)
    if readers[0].GetOutput().GetDimensions() != readers[1].GetOutput().GetDimensions():
        return check(False, "image size differs from the baseline's")
    diff = vtkImageDifference()
    diff.SetInputConnection(readers[0].GetOutputPort())
    diff.SetImageConnection(readers[1].GetOutputPort())
    diff.AllowShiftOff()  # as Testing/Cxx/aqmImageTest.h: a mesh moved by a pixel must not match
    diff.Update()
    error = diff.GetThresholdedError()
    return check(error <= IMAGE_THRESHOLD, "image error %.2f against %s (limit %.0f)"
                 % (error, baseline, IMAGE_THRESHOLD))


def main(argv):
    if len(argv) != 4:
        print(__doc__)
        return 2
    plugin, case, baseline_dir, out_dir = argv
    os.makedirs(out_dir, exist_ok=True)
    LoadPlugin(plugin)
    for name in ("RectanglePacking", "AnisotropicQuadMesher", "MetricTensor", "QuadMeshQuality"):
        check(hasattr(pvs, name), "filter %s is available" % name)
    if FAILURES:
        return 1

    reader, metric, mesher, glyphs = example.build_pipeline(case)
    built = servermanager.Fetch(metric)
    pd = built.GetPointData()
    tensor, ellipse, given = (pd.GetArray(n) for n in ("Metric", "MetricEllipse", "Metric"))
    check(tensor is not None and tensor.GetNumberOfComponents() == 9, "Metric: 9 components")
    check(ellipse is not None and ellipse.GetNumberOfComponents() == 9,
          "MetricEllipse: 9 components")
    source = servermanager.Fetch(reader).GetPointData().GetArray("Metric")
    worst = 0.0
    for i in range(source.GetNumberOfTuples()):
        s, t = source.GetTuple9(i), tensor.GetTuple9(i)
        scale = abs(s[0]) + abs(s[4])
        worst = max(worst, max(abs(s[k] - t[k]) / scale for k in (0, 1, 3, 4)))
    check(worst < 1e-9, "the helper's tensor equals the case's Metric (difference %.2g)" % worst)
    # The helper wrote the array (the input's own "Metric" of the same name has ZZ = 1; the helper's
    # ZZ is the larger in-plane eigenvalue).
    t = tensor.GetTuple9(0)
    larger = 0.5 * (t[0] + t[4]) + ((0.5 * (t[0] - t[4])) ** 2 + t[1] ** 2) ** 0.5
    check(abs(t[8] - larger) <= 1e-12 * larger and abs(t[8] - 1.0) > 1e-6,
          "the helper wrote Metric (ZZ %.6g = larger eigenvalue %.6g)" % (t[8], larger))

    mesh, summary, validity = example.quality(mesher)
    types = {mesh.GetCellType(i) for i in range(mesh.GetNumberOfCells())}
    check(mesh.GetNumberOfCells() > 100 and types == {VTK_QUAD},
          "%d cells, all VTK_QUAD" % mesh.GetNumberOfCells())
    check(valid(validity), "validity: " + validity)
    check(summary["EdgesInBand"] >= 0.9, "edges in band %.3f >= 0.9" % summary["EdgesInBand"])
    check(summary["MetricJacobianMean"] >= 0.9,
          "metric SJ mean %.3f >= 0.9" % summary["MetricJacobianMean"])
    check(summary["MetricJacobianAbove05"] >= 0.98,
          "metric SJ > 0.5 share %.3f >= 0.98" % summary["MetricJacobianAbove05"])
    check(0.85 <= summary["ElementsOverMetricArea"] <= 1.15,
          "elements / metric area %.3f in [0.85, 1.15]" % summary["ElementsOverMetricArea"])

    defaults = pvs.AnisotropicQuadMesher(Input=reader)
    _, dsummary, dvalidity = example.quality(defaults)
    check(dsummary["Quads"] > 100 and dsummary["Triangles"] == 0 and valid(dvalidity),
          "defaults: %d quads, %s" % (dsummary["Quads"], dvalidity))

    view = example.render(mesher, glyphs)
    compare_image(view, baseline_dir, out_dir, "TestPluginPipeline")
    pvs.Delete(view)
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        return 1
    print("TestPluginPipeline: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
