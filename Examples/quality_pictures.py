"""Where a mesh misses the metric, as pictures: the mesher's own per-cell quality arrays on two
bundled cases, for docs/limits.md (and docs/mesh.md) (docs/images/fig10_alignment.png,
docs/images/holes_edge_ratio.png), the cylinder's wall-resolved layer, whole and at its wall
(docs/images/cylinder_layer.png, docs/images/cylinder_wall.png), the airfoil's, whole and at its
trailing edge (docs/images/airfoil_layer.png, docs/images/airfoil_trailing_edge.png), the
backward-facing step's layers, around the step and at its top corner (docs/images/step_layers.png,
docs/images/step_corner.png), the same for the ramp of 45 degrees (docs/images/ramp_layers.png,
docs/images/ramp_corner.png), the cylinder's isotropic far field with
and without the cross field that orients it (docs/images/cylinder_far_field.png,
docs/images/cylinder_far_field_off.png: the mesh's edges only), a quad mended by the edge
rotations at poor quads (docs/images/rotation_on.png, docs/images/rotation_off.png), and the
boundary curves of the step, for boundary conditions (docs/images/step_curves.png: the boundary
edges coloured by the mesh's "BoundaryCurve" point array at their first point), and 9-node quads
against linear ones around a round hole of the case with holes (docs/images/holes_quad9.png),
the four regions of the materials case, their interfaces followed
(docs/images/materials_regions.png), and the wavy channel periodic in x beside its copy moved by
its period, the nodes of its outlet on those of its inlet (docs/images/periodic_channel.png), and
the rotor's sector beside its copy rotated by 45 degrees (docs/images/periodic_sector.png).

    xvfb-run -a -s "-screen 0 1024x768x24 -noreset" pvbatch --no-mpi Examples/quality_pictures.py \\
        --plugin build/lib/paraview-5.11/plugins/AnisotropicQuadMesher/AnisotropicQuadMesher.so \\
        --data Data --out docs/images

(bash scripts/quality-pictures.sh does this.) Each quality picture is the all-quad mesh with its
edges, coloured by one cell array: "Alignment" (the worst angle, in degrees, of a cell's edges to the
nearer principal axis of the metric) on the Figure 10 disk, "EdgeLengthRatio" (the worst metric
edge length ratio max(l, 1/l); the band [1/sqrt 2, sqrt 2] is below sqrt 2 = 1.41) on the case with
holes. Prints the share of cells beyond the targets' thresholds, and for the last two
pictures the 9-node mesh's cells and points and each boundary curve's edges.
"""

import argparse
import os

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction,
                             GetScalarBar, LoadPlugin, SaveScreenshot, Show, XMLPolyDataReader)
from paraview import servermanager
import paraview.simple as pvs
from vtkmodules.numpy_interface import dataset_adapter as dsa


def white_view(size):
    """The render view, of `size` pixels, white, without the orientation axes."""
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    return view


def look_at(view, x, y, half_height):
    """Looks down at (x, y) with `half_height` of the plane above and below it (set as properties:
    a reset camera would keep them)."""
    view.CameraPosition = [x, y, 10.0]
    view.CameraFocalPoint = [x, y, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelScale = half_height


def picture(mesher_cls, data, name, mode_args, array, limits, title, out, camera=None):
    reader = XMLPolyDataReader(FileName=[os.path.join(data, name)])
    mesh = mesher_cls(Input=reader, **mode_args)
    mesh.UpdatePipeline()
    grid = dsa.WrapDataObject(servermanager.Fetch(mesh))
    values = grid.CellData[array] if array else None
    view = white_view([900, 900])
    shown = Show(mesh, view)
    shown.SetRepresentationType("Surface With Edges")
    shown.EdgeColor = [0.2, 0.2, 0.2]
    if array:
        ColorBy(shown, ("CELLS", array))
        lut = GetColorTransferFunction(array)
        lut.ApplyPreset("Cool to Warm", True)
        lut.RescaleTransferFunction(limits[0], limits[1])
        bar = GetScalarBar(lut, view)
        bar.Title = title
        bar.ComponentTitle = ""
        bar.TitleColor = bar.LabelColor = [0, 0, 0]
        shown.SetScalarBarVisibility(view, True)
    else:
        shown.ColorArrayName = ["POINTS", ""]
        shown.AmbientColor = shown.DiffuseColor = [0.85, 0.9, 1.0]
    view.CameraParallelProjection = 1
    if not camera:
        view.ResetCamera()
    else:  # centre x, centre y, half height
        look_at(view, *camera)
    SaveScreenshot(out, view, ImageResolution=[900, 900])
    if array:
        shown.SetScalarBarVisibility(view, False)
    view.Representations.remove(shown)
    return values


def quadratic_picture(mesher_cls, data, name, mode_args, out, camera):
    """The same wall with linear quads (grey) and 9-node quads (their curved edges, blue)."""
    reader = XMLPolyDataReader(FileName=[os.path.join(data, name)])
    linear = mesher_cls(Input=reader, **mode_args)
    second = mesher_cls(Input=reader, OutputCellType=28, **mode_args)
    second.UpdatePipeline()
    view = white_view([900, 900])
    shown = []
    for source, colour, width in ((linear, [0.6, 0.6, 0.6], 1.0), (second, [0.1, 0.3, 0.9], 2.0)):
        s = Show(source, view)
        s.SetRepresentationType("Wireframe")
        s.ColorArrayName = ["POINTS", ""]
        s.AmbientColor = s.DiffuseColor = colour
        s.LineWidth = width
        s.NonlinearSubdivisionLevel = 4
        shown.append(s)
    view.CameraParallelProjection = 1
    look_at(view, *camera)
    SaveScreenshot(out, view, ImageResolution=[900, 900])
    for s in shown:
        view.Representations.remove(s)
    grid = servermanager.Fetch(second)
    return grid.GetNumberOfCells(), grid.GetNumberOfPoints()


def edge_uses(grid):
    """{(smaller, larger point): [(a, b) as each cell runs the edge, ...]} of a mesh's cells."""
    directed = {}
    for c in range(grid.GetNumberOfCells()):
        ids = grid.GetCell(c).GetPointIds()
        n = ids.GetNumberOfIds()
        for k in range(n):
            a, b = ids.GetId(k), ids.GetId((k + 1) % n)
            directed.setdefault((min(a, b), max(a, b)), []).append((a, b, c))
    return directed


def edge_source(grid, edges, name, values):
    """A source of the lines `edges` (point pairs of grid) with the cell array `name`."""
    from vtkmodules.vtkCommonCore import vtkIntArray, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    lines, labels = vtkCellArray(), vtkIntArray()
    labels.SetName(name)
    for (a, b), v in zip(edges, values):
        lines.InsertNextCell(2, (a, b))
        labels.InsertNextValue(v)
    data = vtkPolyData()
    points = vtkPoints()
    points.DeepCopy(grid.GetPoints())
    data.SetPoints(points)
    data.SetLines(lines)
    data.GetCellData().AddArray(labels)
    source = pvs.TrivialProducer()
    source.GetClientSideObject().SetOutput(data)
    return source


def categories(shown, view, array, title, word, values, preset):
    """Colours `shown` by the cell array `array` as categories (the keys of `values`, each
    annotated "word k"), with a black-lettered scalar bar titled `title`."""
    ColorBy(shown, ("CELLS", array))
    lut = GetColorTransferFunction(array)
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = sum(([str(c), "%s %d" % (word, c)] for c in sorted(values)), [])
    lut.ApplyPreset(preset, True)
    bar = GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    shown.SetScalarBarVisibility(view, True)


def frame(view, grid, size, shift, margin):
    """A parallel view of the whole of `grid` in a picture of `size` pixels: its centre moved right
    by `shift` of its width (room for the scalar bar), `margin` times the larger half extent."""
    view.CameraParallelProjection = 1
    x0, x1, y0, y1 = grid.GetBounds()[:4]
    look_at(view, 0.5 * (x0 + x1) + shift * (x1 - x0), 0.5 * (y0 + y1),
            margin * max(y1 - y0, (x1 - x0) * size[1] / float(size[0])))


def curves_picture(mesher_cls, data, name, mode_args, out):
    """The mesh's edges, and its boundary edges thick, coloured by curve (BoundaryCurve at the
    point each leaves, the domain on its left). Returns {curve: edges}."""
    reader = XMLPolyDataReader(FileName=[os.path.join(data, name)])
    mesh = mesher_cls(Input=reader, **mode_args)
    mesh.UpdatePipeline()
    grid = servermanager.Fetch(mesh)
    curve = grid.GetPointData().GetArray("BoundaryCurve")
    edges, values, counts = [], [], {}
    for uses in edge_uses(grid).values():
        if len(uses) == 1:
            a, b, _ = uses[0]
            edges.append((a, b))
            values.append(curve.GetValue(a))
            counts[curve.GetValue(a)] = counts.get(curve.GetValue(a), 0) + 1
    source = edge_source(grid, edges, "curve", values)
    view = white_view([1600, 560])
    shown_mesh = Show(mesh, view)
    shown_mesh.SetRepresentationType("Wireframe")
    shown_mesh.ColorArrayName = ["POINTS", ""]
    shown_mesh.AmbientColor = shown_mesh.DiffuseColor = [0.7, 0.7, 0.7]
    shown = Show(source, view)
    shown.LineWidth = 6.0
    categories(shown, view, "curve", "BoundaryCurve", "curve", counts, "Brewer Qualitative Set1")
    frame(view, grid, [1600, 560], 0.04, 0.6)
    SaveScreenshot(out, view, ImageResolution=[1600, 560])
    shown.SetScalarBarVisibility(view, False)
    view.Representations.remove(shown)
    view.Representations.remove(shown_mesh)
    view.ViewSize = [900, 900]
    return counts


def regions_picture(mesher_cls, data, name, mode_args, out):
    """The mesh of a domain of regions, its cells coloured by Region, the edges between regions
    thick and black. Returns ({label: cells}, edges between regions)."""
    reader = XMLPolyDataReader(FileName=[os.path.join(data, name)])
    mesh = mesher_cls(Input=reader, RegionArray="Region", **mode_args)
    mesh.UpdatePipeline()
    grid = servermanager.Fetch(mesh)
    region = grid.GetCellData().GetArray("Region")
    cells = {}
    for c in range(grid.GetNumberOfCells()):
        cells[region.GetValue(c)] = cells.get(region.GetValue(c), 0) + 1
    between = [(u[0][0], u[0][1]) for u in edge_uses(grid).values()
               if len(u) == 2 and region.GetValue(u[0][2]) != region.GetValue(u[1][2])]
    view = white_view([1600, 820])
    shown_mesh = Show(mesh, view)
    shown_mesh.SetRepresentationType("Surface With Edges")
    shown_mesh.EdgeColor = [0.25, 0.25, 0.25]
    shown_mesh.Ambient, shown_mesh.Diffuse = 0.4, 0.7  # the pastel colours as they are
    categories(shown_mesh, view, "Region", "Region", "region", cells, "Brewer Qualitative Pastel1")
    shown = Show(edge_source(grid, between, "interface", [1] * len(between)), view)
    shown.LineWidth = 5.0
    shown.ColorArrayName = ["POINTS", ""]
    shown.AmbientColor = shown.DiffuseColor = [0.0, 0.0, 0.0]
    frame(view, grid, [1600, 820], 0.06, 0.6)
    SaveScreenshot(out, view, ImageResolution=[1600, 820])
    shown_mesh.SetScalarBarVisibility(view, False)
    view.Representations.remove(shown)
    view.Representations.remove(shown_mesh)
    view.ViewSize = [900, 900]
    return cells, len(between)


def periodic_picture(mesher_cls, data, name, mode_args, shift, out, degrees=0.0, size=(1600, 640)):
    """The mesh of a domain periodic by `shift` (PeriodicTranslation1), or by a rotation of
    `degrees` about the origin (PeriodicRotation), beside its copy moved so: the edges grey, the
    copy's blue, the points that have a source (PeriodicSource) as black dots, where the copy's
    source points fall on them. Returns (cells, image points)."""
    reader = XMLPolyDataReader(FileName=[os.path.join(data, name)])
    periodic = (dict(PeriodicRotation=[0.0, 0.0, degrees]) if degrees
                else dict(PeriodicTranslation1=list(shift)))
    mesh = mesher_cls(Input=reader, **periodic, **mode_args)
    mesh.UpdatePipeline()
    grid = servermanager.Fetch(mesh)
    source = grid.GetPointData().GetArray("PeriodicSource")
    images = [p for p in range(grid.GetNumberOfPoints()) if source.GetValue(p) >= 0]
    copy = pvs.Transform(Input=mesh)
    if degrees:
        copy.Transform.Rotate = [0.0, 0.0, degrees]
    else:
        copy.Transform.Translate = [shift[0], shift[1], 0.0]
    copy.UpdatePipeline()
    view = white_view(list(size))
    for shown_source, colour in ((mesh, [0.35, 0.35, 0.35]), (copy, [0.2, 0.45, 0.85])):
        shown = Show(shown_source, view)
        shown.SetRepresentationType("Wireframe")
        shown.ColorArrayName = ["POINTS", ""]
        shown.AmbientColor = shown.DiffuseColor = colour
        shown.LineWidth = 1.5
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    dots, verts = vtkPoints(), vtkCellArray()
    for p in images:
        verts.InsertNextCell(1, (dots.InsertNextPoint(grid.GetPoint(p)),))
    marked = vtkPolyData()
    marked.SetPoints(dots)
    marked.SetVerts(verts)
    producer = pvs.TrivialProducer()
    producer.GetClientSideObject().SetOutput(marked)
    shown = Show(producer, view)
    shown.SetRepresentationType("Points")
    shown.PointSize = 9.0
    shown.RenderPointsAsSpheres = 1
    shown.ColorArrayName = ["POINTS", ""]
    shown.AmbientColor = shown.DiffuseColor = [0.0, 0.0, 0.0]
    both = servermanager.Fetch(copy).GetBounds()
    mine = grid.GetBounds()
    x0, x1 = min(mine[0], both[0]), max(mine[1], both[1])
    y0, y1 = min(mine[2], both[2]), max(mine[3], both[3])
    view.CameraParallelProjection = 1
    look_at(view, 0.5 * (x0 + x1), 0.5 * (y0 + y1),
            0.55 * max(y1 - y0, (x1 - x0) * size[1] / float(size[0])))
    SaveScreenshot(out, view, ImageResolution=list(size))
    for r in list(view.Representations):
        view.Representations.remove(r)
    view.ViewSize = [900, 900]
    return grid.GetNumberOfCells(), len(images)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    LoadPlugin(args.plugin)  # adds the filters to paraview.simple
    mesher = pvs.AnisotropicQuadMesher
    mode = dict(MetricMode="Direction/Size/Aspect", DirectionArray="X2", SizeArray="BaseSize",
                AspectRatioArray="AspectRatio")
    os.makedirs(args.out, exist_ok=True)
    alignment = picture(mesher, args.data, "fig10_disk.vtp", mode, "Alignment", (0.0, 30.0),
                        "worst edge alignment (degrees)",
                        os.path.join(args.out, "fig10_alignment.png"))
    print("fig10_disk: %d cells, %.1f%% with an edge more than 10 degrees off the metric's axes"
          % (len(alignment), 100.0 * float((alignment > 10.0).sum()) / len(alignment)))
    ratio = picture(mesher, args.data, "holes_reentrant.vtp", mode, "EdgeLengthRatio",
                    (1.0, 2.0), "worst metric edge length ratio",
                    os.path.join(args.out, "holes_edge_ratio.png"))
    print("holes_reentrant: %d cells, %.1f%% with an edge outside the metric band"
          % (len(ratio), 100.0 * float((ratio > 2.0 ** 0.5).sum()) / len(ratio)))
    for out, camera in (("cylinder_layer.png", (0.0, 0.0, 1.0)), ("cylinder_wall.png", (0.0, 0.52, 0.06))):
        sj = picture(mesher, args.data, "cylinder_layer.vtp", mode, "MetricScaledJacobian",
                     (0.5, 1.0), "metric scaled Jacobian", os.path.join(args.out, out), camera)
    print("cylinder_layer: %d cells, metric scaled Jacobian min %.3f"
          % (len(sj), float(sj.min())))
    for out, camera in (("airfoil_layer.png", (0.5, 0.0, 0.7)),
                        ("airfoil_trailing_edge.png", (0.997, 0.0, 0.006))):
        sj = picture(mesher, args.data, "airfoil_layer.vtp", mode, "MetricScaledJacobian",
                     (0.5, 1.0), "metric scaled Jacobian", os.path.join(args.out, out), camera)
    print("airfoil_layer: %d cells, metric scaled Jacobian min %.3f" % (len(sj), float(sj.min())))
    tensor = dict(MetricMode="Tensor", TensorArray="Metric")
    for out, camera in (("step_layers.png", (1.0, 0.5, 0.55)),
                        ("step_corner.png", (1.0, 0.5, 0.03))):
        sj = picture(mesher, args.data, "step_layers.vtp", tensor, "MetricScaledJacobian",
                     (0.5, 1.0), "metric scaled Jacobian", os.path.join(args.out, out), camera)
    print("step_layers: %d cells, metric scaled Jacobian min %.3f" % (len(sj), float(sj.min())))
    for out, camera in (("ramp_layers.png", (1.25, 0.5, 0.55)),
                        ("ramp_corner.png", (1.0, 0.5, 0.03))):
        sj = picture(mesher, args.data, "ramp_layers.vtp", tensor, "MetricScaledJacobian",
                     (0.5, 1.0), "metric scaled Jacobian", os.path.join(args.out, out), camera)
    print("ramp_layers: %d cells, metric scaled Jacobian min %.3f" % (len(sj), float(sj.min())))
    for out, orient in (("cylinder_far_field.png", 1), ("cylinder_far_field_off.png", 0)):
        picture(mesher, args.data, "cylinder_layer.vtp", dict(mode, OrientIsotropicRegions=orient),
                None, None, None, os.path.join(args.out, out), (0.0, 1.2, 0.8))
    # The edge rotations at poor quads: the quad below 0.3 that one rotation mends, with and
    # without them.
    for out, rotate in (("rotation_on.png", 1), ("rotation_off.png", 0)):
        sj = picture(mesher, args.data, "wavy_annulus_turning.vtp",
                     dict(tensor, RotatePoorQuads=rotate), "MetricScaledJacobian", (0.2, 1.0),
                     "metric scaled Jacobian", os.path.join(args.out, out),
                     (0.0034, -0.0035, 0.006))
        print("wavy_annulus_turning, rotations %d: metric scaled Jacobian min %.3f"
              % (rotate, float(sj.min())))
    cells, points = quadratic_picture(mesher, args.data, "holes_reentrant.vtp", mode,
                                      os.path.join(args.out, "holes_quad9.png"),
                                      (25.0, 25.0, 10.0))
    print("holes_reentrant, 9-node quads: %d cells, %d points" % (cells, points))
    counts = curves_picture(mesher, args.data, "step_layers.vtp", tensor,
                            os.path.join(args.out, "step_curves.png"))
    print("step_layers: boundary curves (edges) %s" % sorted(counts.items()))
    cells, between = regions_picture(mesher, args.data, "materials.vtp", mode,
                                     os.path.join(args.out, "materials_regions.png"))
    print("materials: cells per region %s, %d edges between regions" % (sorted(cells.items()), between))
    cells, images = periodic_picture(mesher, args.data, "periodic_channel.vtp", mode, (100.0, 0.0),
                                     os.path.join(args.out, "periodic_channel.png"))
    print("periodic_channel: %d cells, %d points paired with their sources" % (cells, images))
    cells, images = periodic_picture(mesher, args.data, "periodic_sector.vtp", mode, (0.0, 0.0),
                                     os.path.join(args.out, "periodic_sector.png"), 45.0,
                                     (900, 900))
    print("periodic_sector: %d cells, %d points paired with their sources" % (cells, images))


if __name__ == "__main__":
    main()
