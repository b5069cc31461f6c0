// Periodic boundaries (vtkAnisotropicMeshingBase::PeriodicTranslation1/2 and PeriodicRotation,
// Filters/Core/aqmPeriodic.h). On the bundled wavy channel (Data/periodic_channel.vtp, periodic in
// x by 100), on the bundled materials case periodic in x (regions: its sides in regions 1 and 3),
// and, built here under a metric at 30 degrees to the sides, on a laminate of two regions and a
// cell with a hole (both periodic both ways), two translated holes (their sides run the same way
// as their sources), a sector of 60 degrees periodic by its rotation and one of 45 degrees of two
// regions, linear and 9-node: the mesh valid; every point on an image side has as PeriodicSource
// the point that the motion moves onto it (the corners of a cell periodic both ways: the one
// corner that is no image), every other point -1, the sources one for one; the same mesh again,
// on one thread and on two. Without the translation the sides' nodes do not match (the check can
// fail). The Gmsh writer's $Periodic section: its links rigid motions, each taking its pairs'
// sources onto their images. Errors, with empty output: a motion pairing no curve (a rotation
// about another centre too), a curve both image and source, a translation of zero length,
// regions meeting an image and its source at different places (materials periodic in y); the
// writer's bad PeriodicSource arrays. Usage: TestPeriodic DATA_DIR
#include "aqmTest.h"

#include "Core/aqmError.h"
#include "Core/aqmGmshWriter.h"
#include "aqmVTKInput.h"
#include "vtkAnisotropicQuadMesher.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Run
{
  vtkSmartPointer<vtkUnstructuredGrid> Mesh;
  std::string Errors;
};

/// The mesher on `input` with the translations (none where both are 0); the channel's arrays when
/// `arrays`, else a uniform metric of size `size`, aspect ratio 2.5, long side at 30 degrees.
Run MeshIt(vtkPolyData* input, bool arrays, const double t1[2], const double t2[2],
  int cellType = VTK_QUAD, const char* regions = nullptr, double size = 0.08,
  const double rotation[3] = nullptr)
{
  vtkNew<vtkAnisotropicQuadMesher> mesher;
  aqmtest::ErrorCapture capture(mesher);
  mesher->SetInputData(input);
  if (arrays)
  {
    mesher->SetMetricMode(vtkAnisotropicQuadMesher::DIRECTION_SIZE_ASPECT);
    mesher->SetDirectionArray("X2");
    mesher->SetSizeArray("BaseSize");
    mesher->SetAspectRatioArray("AspectRatio");
  }
  else
  {
    mesher->SetUniformSize(size);
    mesher->SetUniformAspectRatio(2.5);
    mesher->SetUniformAngle(30.0);
  }
  mesher->SetPeriodicTranslation1(t1[0], t1[1]);
  mesher->SetPeriodicTranslation2(t2[0], t2[1]);
  if (rotation)
  {
    mesher->SetPeriodicRotation(rotation);
  }
  mesher->SetOutputCellType(cellType);
  mesher->SetRegionArray(regions);
  mesher->Update();
  Run run;
  run.Errors = capture.Text;
  run.Mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  run.Mesh->ShallowCopy(mesher->GetOutput());
  return run;
}

/// A point's coordinates (a copy: vtkDataSet::GetPoint(id) returns one buffer for every call).
std::array<double, 3> At(vtkDataSet* mesh, vtkIdType p)
{
  std::array<double, 3> x;
  mesh->GetPoint(p, x.data());
  return x;
}

/// The points of `mesh` on the line `coordinate` (0: x, 1: y) = value, within 1e-9.
std::vector<vtkIdType> OnLine(vtkUnstructuredGrid* mesh, int coordinate, double value)
{
  std::vector<vtkIdType> ids;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    if (std::fabs(At(mesh, p)[coordinate] - value) <= 1e-9)
    {
      ids.push_back(p);
    }
  }
  return ids;
}

/// Checks the PeriodicSource array of a valid `mesh` periodic by `shifts` (each along one axis,
/// its image side at `image[k]` on that axis): a point on one image side only has its source at
/// its position less that shift; a corner on two, the corner less both; every other point -1; on
/// each image side as many points as on its source side, their sources distinct.
void CheckSources(const std::string& what, vtkUnstructuredGrid* mesh,
  const std::vector<std::array<double, 2>>& shifts, const std::vector<double>& image)
{
  AQM_CHECK(aqmtest::IsValidMesh(aqmtest::FieldString(mesh, "MeshValidity")),
    what << ": " << aqmtest::FieldString(mesh, "MeshValidity"));
  vtkDataArray* source = mesh->GetPointData()->GetArray("PeriodicSource");
  AQM_CHECK(source, what << ": no PeriodicSource array");
  if (!source)
  {
    return;
  }
  int pairs = 0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    const auto x = At(mesh, p);
    double want[2] = { x[0], x[1] };
    bool onImage = false;
    for (size_t k = 0; k < shifts.size(); ++k)
    {
      const int axis = shifts[k][0] != 0.0 ? 0 : 1;
      if (std::fabs(x[axis] - image[k]) <= 1e-9)
      {
        onImage = true;
        want[0] -= shifts[k][0];
        want[1] -= shifts[k][1];
      }
    }
    const vtkIdType s = static_cast<vtkIdType>(source->GetTuple1(p));
    if (!onImage)
    {
      AQM_CHECK(s == -1, what << ": point " << p << " off the image sides has source " << s);
      continue;
    }
    ++pairs;
    AQM_CHECK(s >= 0 && s < mesh->GetNumberOfPoints(), what << ": point " << p << " source " << s);
    if (s >= 0 && s < mesh->GetNumberOfPoints())
    {
      const auto y = At(mesh, s);
      AQM_CHECK(std::hypot(y[0] - want[0], y[1] - want[1]) <= 1e-9,
        what << ": point " << p << " at (" << x[0] << ", " << x[1] << ") has its source at ("
             << y[0] << ", " << y[1] << "), not (" << want[0] << ", " << want[1] << ")");
    }
  }
  for (size_t k = 0; k < shifts.size(); ++k)
  {
    const int axis = shifts[k][0] != 0.0 ? 0 : 1;
    const double from = image[k] - shifts[k][axis];
    const auto images = OnLine(mesh, axis, image[k]), sources = OnLine(mesh, axis, from);
    AQM_CHECK(images.size() == sources.size() && images.size() >= 3,
      what << ": " << images.size() << " points on the image side, " << sources.size()
           << " on the source side");
  }
  AQM_CHECK(aqmtest::JsonNumber(aqmtest::FieldString(mesh, "Periodic"), "Points") == pairs,
    what << ": the summary " << aqmtest::FieldString(mesh, "Periodic") << " against " << pairs);
}

/// The largest distance from a point of the side `axis` = `image` to the nearest point of the
/// side at `image - shift`, translated (0 when every node has its partner).
double Mismatch(vtkUnstructuredGrid* mesh, int axis, double image, double shift)
{
  const auto images = OnLine(mesh, axis, image), sources = OnLine(mesh, axis, image - shift);
  double worst = images.size() == sources.size() ? 0.0 : 1e300;
  for (const vtkIdType p : images)
  {
    double best = 1e300;
    for (const vtkIdType s : sources)
    {
      best = std::min(best, std::fabs(At(mesh, p)[1 - axis] - At(mesh, s)[1 - axis]));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

/// The rectangle [0, 2] x [0, 1] (its sides sampled every 0.25) with a hole of radius 0.3 at
/// (1, 0.5), as closed polylines.
vtkSmartPointer<vtkPolyData> Cell()
{
  std::vector<std::array<double, 3>> pts;
  std::vector<vtkIdType> outer, hole;
  const double corners[4][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 0, 1 } };
  for (int k = 0; k < 4; ++k)
  {
    const double* a = corners[k];
    const double* b = corners[(k + 1) % 4];
    const int n = static_cast<int>(std::lround(std::hypot(b[0] - a[0], b[1] - a[1]) / 0.25));
    for (int i = 0; i < n; ++i)
    {
      outer.push_back(static_cast<vtkIdType>(pts.size()));
      pts.push_back({ a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n, 0.0 });
    }
  }
  outer.push_back(outer.front());
  for (int i = 0; i < 48; ++i)
  {
    const double t = -2.0 * M_PI * i / 48;
    hole.push_back(static_cast<vtkIdType>(pts.size()));
    pts.push_back({ 1.0 + 0.3 * std::cos(t), 0.5 + 0.3 * std::sin(t), 0.0 });
  }
  hole.push_back(hole.front());
  return aqmtest::MakePolyData(pts, {}, { outer, hole });
}

/// The $Periodic section of a .msh: its links' translations and node pairs' positions checked;
/// returns the number of links of each dimension (points, curves).
std::array<int, 2> CheckGmshLinks(const std::string& what, vtkUnstructuredGrid* mesh)
{
  std::array<int, 2> count{ { 0, 0 } };
  std::ostringstream out;
  try
  {
    aqm::WriteGmsh(aqm::ToPlanarCellMesh(mesh), out);
  }
  catch (const aqm::InputError& e)
  {
    AQM_CHECK(false, what << ": the writer failed: " << e.what());
    return count;
  }
  const std::string text = out.str();
  const size_t at = text.find("$Periodic\n");
  AQM_CHECK(at != std::string::npos, what << ": no $Periodic section");
  if (at == std::string::npos)
  {
    return count;
  }
  std::istringstream in(text.substr(at + 10));
  size_t links = 0;
  in >> links;
  for (size_t l = 0; l < links && in; ++l)
  {
    int dim = 0, tag = 0, master = 0, affine = 0;
    in >> dim >> tag >> master >> affine;
    double a[16] = {};
    for (int k = 0; k < 16; ++k)
    {
      in >> a[k];
    }
    // A rigid motion of the plane: [C -S 0 Tx; S C 0 Ty; 0 0 1 0; 0 0 0 1].
    AQM_CHECK(affine == 16 && a[0] == a[5] && a[1] == -a[4] &&
        std::fabs(a[0] * a[0] + a[4] * a[4] - 1.0) <= 1e-12 && a[10] == 1 && a[15] == 1 &&
        a[2] == 0 && a[6] == 0 && a[8] == 0 && a[9] == 0 && a[11] == 0 && a[12] == 0 &&
        a[13] == 0 && a[14] == 0,
      what << ": link " << l << " is not a rigid motion of the plane");
    ++count[dim == 0 ? 0 : 1];
    size_t pairs = 0;
    in >> pairs;
    for (size_t k = 0; k < pairs; ++k)
    {
      long long image = 0, source = 0;
      in >> image >> source;
      const auto x = At(mesh, image - 1);
      const auto y = At(mesh, source - 1);
      AQM_CHECK(std::hypot(a[0] * y[0] + a[1] * y[1] + a[3] - x[0],
                  a[4] * y[0] + a[5] * y[1] + a[7] - x[1]) <= 1e-9,
        what << ": link " << l << " pairs node " << image << " with " << source
             << ", which its motion does not take there");
    }
  }
  std::string end;
  in >> end;
  AQM_CHECK(end == "$EndPeriodic", what << ": the section ends with " << end);
  return count;
}

void Channel(const std::string& dataDir)
{
  auto input = aqmtest::ReadCase(dataDir, "periodic_channel.vtp");
  const double t[2] = { 100.0, 0.0 }, none[2] = { 0.0, 0.0 };
  for (const int cellType : { VTK_QUAD, VTK_BIQUADRATIC_QUAD })
  {
    const std::string what =
      std::string("channel") + (cellType == VTK_QUAD ? "" : " (9-node cells)");
    const Run run = MeshIt(input, true, t, none, cellType);
    AQM_CHECK(run.Errors.empty(), what << ": " << run.Errors);
    CheckSources(what, run.Mesh, { { { 100.0, 0.0 } } }, { 100.0 });
    AQM_CHECK(Mismatch(run.Mesh, 0, 100.0, 100.0) <= 1e-9, what << ": the sides differ");
    // The same mesh again, on one thread and on two.
    for (const int threads : { 1, 2 })
    {
      vtkSMPTools::Initialize(threads);
      const Run again = MeshIt(input, true, t, none, cellType);
      AQM_CHECK(aqmtest::SamePoints(run.Mesh, again.Mesh),
        what << ": not the same mesh again on " << threads << " thread(s)");
    }
    vtkSMPTools::Initialize(0);
    const auto links = CheckGmshLinks(what, run.Mesh);
    AQM_CHECK(links[0] == 2 && links[1] == 1,
      what << ": " << links[0] << " point links and " << links[1] << " curve links");
  }
  // Without the translation the smoothing slides the sides' nodes each its own way.
  const Run free = MeshIt(input, true, none, none);
  AQM_CHECK(!free.Mesh->GetPointData()->GetArray("PeriodicSource"), "a PeriodicSource array");
  AQM_CHECK(Mismatch(free.Mesh, 0, 100.0, 100.0) > 1e-6,
    "without the translation the sides match anyway: the check could not fail");

  // Errors, with empty output.
  struct Bad
  {
    double T1[2], T2[2];
    const char* Regions;
    const char* Expected;
  };
  const Bad bad[] = {
    { { 50.0, 0.0 }, { 0.0, 0.0 }, nullptr,
      "no boundary curve is another moved by the periodic translation (50, 0)" },
    { { 100.0, 0.0 }, { -100.0, 0.0 }, nullptr, "both a periodic image and the source" },
    { { 0.0, 1e-12 }, { 0.0, 0.0 }, nullptr, "moves the domain by less than 1e-7 of its extent" },
  };
  for (const Bad& b : bad)
  {
    const Run run = MeshIt(input, true, b.T1, b.T2, VTK_QUAD, b.Regions);
    AQM_CHECK(run.Errors.find(b.Expected) != std::string::npos,
      "(" << b.T1[0] << ", " << b.T1[1] << "): the error " << run.Errors);
    AQM_CHECK(run.Mesh->GetNumberOfCells() == 0, "an output despite the error " << run.Errors);
  }
}

/// The background mesh of a grid of (rows + 1) x (cols + 1) points, row by row: its quads
/// counter-clockwise, and the cell array "Region" labelling row j's quads label(j).
vtkSmartPointer<vtkPolyData> LabelledGrid(const std::vector<std::array<double, 3>>& pts, int rows,
  int cols, const std::function<int(int)>& label)
{
  std::vector<std::vector<vtkIdType>> quads;
  vtkNew<vtkIntArray> region;
  region->SetName("Region");
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < cols; ++i)
    {
      const vtkIdType a = j * (cols + 1) + i;
      std::vector<vtkIdType> q{ a, a + 1, a + cols + 2, a + cols + 1 };
      const auto &p = pts[q[0]], &r = pts[q[2]], &u = pts[q[1]], &v = pts[q[3]];
      if ((r[0] - p[0]) * (v[1] - u[1]) - (r[1] - p[1]) * (v[0] - u[0]) < 0.0)
      {
        std::reverse(q.begin() + 1, q.end());
      }
      quads.push_back(q);
      region->InsertNextValue(label(j));
    }
  }
  auto input = aqmtest::MakePolyData(pts, quads, {});
  input->GetCellData()->AddArray(region);
  return input;
}

/// Regions: the bundled materials case periodic in x (its left side in region 1, its right side
/// in region 3), linear and 9-node; in y its interfaces meet the top and the bottom at different
/// places, an error.
void Materials(const std::string& dataDir)
{
  auto materials = aqmtest::ReadCase(dataDir, "materials.vtp");
  const double across[2] = { 200.0, 0.0 }, up[2] = { 0.0, 100.0 }, none[2] = { 0.0, 0.0 };
  for (const int cellType : { VTK_QUAD, VTK_BIQUADRATIC_QUAD })
  {
    const std::string what =
      std::string("materials") + (cellType == VTK_QUAD ? "" : " (9-node cells)");
    const Run run = MeshIt(materials, true, across, none, cellType, "Region");
    AQM_CHECK(run.Errors.empty() || cellType != VTK_QUAD, what << ": " << run.Errors);
    AQM_CHECK(run.Mesh->GetCellData()->GetArray("Region"), what << ": no Region array");
    CheckSources(what, run.Mesh, { { { 200.0, 0.0 } } }, { 200.0 });
    const auto links = CheckGmshLinks(what, run.Mesh);
    AQM_CHECK(links[0] == 2 && links[1] == 1,
      what << ": " << links[0] << " point links and " << links[1] << " curve links");
  }
  const Run both = MeshIt(materials, true, across, up, VTK_QUAD, "Region");
  AQM_CHECK(
    both.Errors.find("no region's boundary runs where it is moved back") != std::string::npos &&
      both.Errors.find("the boundary from (0, 100) to (110, 100)") != std::string::npos,
    "materials periodic in y: " << both.Errors);
  AQM_CHECK(both.Mesh->GetNumberOfCells() == 0, "materials periodic in y: an output");
}

/// A laminate periodic both ways: [0, 2] x [0, 1], a layer of region 2 between the curves
/// y = 0.4 + 0.1 sin(pi x) and 0.3 above them in region 1, as 16 x 10 quads (rows 4 to 6 in the
/// layer); its interfaces meet both sides, whose points match.
void Laminate()
{
  const int nx = 16, ny = 10;
  std::vector<std::array<double, 3>> pts;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      const double x = 2.0 * i / nx;
      const double wave = i == 0 || i == nx ? 0.0 : 0.1 * std::sin(M_PI * x);
      const double a = 0.4 + wave, b = 0.7 + wave;
      const double y = j <= 4
        ? a * j / 4.0
        : (j <= 7 ? a + (b - a) * (j - 4) / 3.0 : b + (1.0 - b) * (j - 7) / 3.0);
      pts.push_back({ x, y, 0.0 });
    }
  }
  auto input = LabelledGrid(pts, ny, nx, [](int j) { return j >= 4 && j < 7 ? 2 : 1; });
  const double tx[2] = { 2.0, 0.0 }, ty[2] = { 0.0, 1.0 };
  const Run run = MeshIt(input, false, tx, ty, VTK_QUAD, "Region");
  AQM_CHECK(run.Errors.empty(), "laminate: " << run.Errors);
  CheckSources("laminate", run.Mesh, { { { 2.0, 0.0 } }, { { 0.0, 1.0 } } }, { 2.0, 1.0 });
  const auto links = CheckGmshLinks("laminate", run.Mesh);
  // Points: the three image corners, the two interface ends on the right side; curves: the
  // right side's three pieces (its regions'), the top.
  AQM_CHECK(links[0] == 5 && links[1] == 4,
    "laminate: " << links[0] << " point links and " << links[1] << " curve links");
}

void UnitCell()
{
  auto input = Cell();
  const double tx[2] = { 2.0, 0.0 }, ty[2] = { 0.0, 1.0 }, none[2] = { 0.0, 0.0 };
  for (const int cellType : { VTK_QUAD, VTK_BIQUADRATIC_QUAD })
  {
    const std::string what = std::string("cell") + (cellType == VTK_QUAD ? "" : " (9-node cells)");
    const Run run = MeshIt(input, false, tx, ty, cellType);
    AQM_CHECK(run.Errors.empty(), what << ": " << run.Errors);
    CheckSources(what, run.Mesh, { { { 2.0, 0.0 } }, { { 0.0, 1.0 } } }, { 2.0, 1.0 });
    const auto links = CheckGmshLinks(what, run.Mesh);
    // The three image corners to the origin's; the right side to the left, the top to the bottom.
    AQM_CHECK(links[0] == 3 && links[1] == 2,
      what << ": " << links[0] << " point links and " << links[1] << " curve links");
  }
  const Run free = MeshIt(input, false, none, none);
  AQM_CHECK(Mismatch(free.Mesh, 0, 2.0, 2.0) > 1e-6 || Mismatch(free.Mesh, 1, 1.0, 1.0) > 1e-6,
    "cell: without the translations the sides match anyway");
}

/// Two square holes of side 0.5, the second the first moved by (1.5, 0), in the rectangle
/// [0, 3] x [0, 1], under the uniform metric of size 0.05: the holes' sides (several packed
/// cells each) are the only chains that translation pairs, each run the same way as its source
/// (not reversed, as the sides of one loop are).
void TwoHoles()
{
  std::vector<std::array<double, 3>> pts;
  std::vector<std::vector<vtkIdType>> lines;
  auto loop = [&](const std::vector<std::array<double, 2>>& corners, double spacing)
  {
    std::vector<vtkIdType> ids;
    for (size_t k = 0; k < corners.size(); ++k)
    {
      const auto a = corners[k], b = corners[(k + 1) % corners.size()];
      const int n =
        std::max(1, static_cast<int>(std::lround(std::hypot(b[0] - a[0], b[1] - a[1]) / spacing)));
      for (int i = 0; i < n; ++i)
      {
        ids.push_back(static_cast<vtkIdType>(pts.size()));
        pts.push_back({ a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n, 0.0 });
      }
    }
    ids.push_back(ids.front());
    lines.push_back(ids);
  };
  loop({ { 0, 0 }, { 3, 0 }, { 3, 1 }, { 0, 1 } }, 0.25);
  for (const double cx : { 0.75, 2.25 })
  {
    loop(
      { { cx - 0.25, 0.25 }, { cx - 0.25, 0.75 }, { cx + 0.25, 0.75 }, { cx + 0.25, 0.25 } }, 0.1);
  }
  auto input = aqmtest::MakePolyData(pts, {}, lines);
  const double t[2] = { 1.5, 0.0 }, none[2] = { 0.0, 0.0 };
  const Run run = MeshIt(input, false, t, none, VTK_QUAD, nullptr, 0.05);
  AQM_CHECK(run.Errors.empty(), "two holes: " << run.Errors);
  AQM_CHECK(aqmtest::IsValidMesh(aqmtest::FieldString(run.Mesh, "MeshValidity")),
    "two holes: " << aqmtest::FieldString(run.Mesh, "MeshValidity"));
  vtkDataArray* source = run.Mesh->GetPointData()->GetArray("PeriodicSource");
  AQM_CHECK(source, "two holes: no PeriodicSource array");
  auto onHole = [&](const std::array<double, 3>& x, double cx)
  { return std::fabs(std::max(std::fabs(x[0] - cx), std::fabs(x[1] - 0.5)) - 0.25) <= 1e-9; };
  int images = 0, onSecond = 0, onFirst = 0;
  for (vtkIdType p = 0; source && p < run.Mesh->GetNumberOfPoints(); ++p)
  {
    const auto x = At(run.Mesh, p);
    onSecond += onHole(x, 2.25);
    onFirst += onHole(x, 0.75);
    const vtkIdType s = static_cast<vtkIdType>(source->GetTuple1(p));
    if (s < 0)
    {
      AQM_CHECK(!onHole(x, 2.25), "two holes: point " << p << " on the second hole has no source");
      continue;
    }
    ++images;
    const auto y = At(run.Mesh, s);
    AQM_CHECK(onHole(x, 2.25) && std::hypot(x[0] - y[0] - 1.5, x[1] - y[1]) <= 1e-9,
      "two holes: point " << p << " has its source " << s << " elsewhere");
  }
  AQM_CHECK(images == onSecond && onFirst == onSecond && images >= 24,
    "two holes: " << images << " images, " << onFirst << " and " << onSecond
                  << " points on the holes");
  const auto links = CheckGmshLinks("two holes", run.Mesh);
  AQM_CHECK(links[0] == 4, "two holes: " << links[0] << " point links (the second hole's corners)");
}

/// Checks the PeriodicSource array of a valid mesh of a sector of the annulus 1 <= r <= 2 between
/// the angles 0 and `degrees`, periodic by the rotation by `degrees` about the origin: every point
/// of its side at `degrees` (within 1e-9) has as source the point it is rotated from, no other
/// point one; that side has as many points as the side at 0, at least 5.
void CheckRotated(const std::string& what, vtkUnstructuredGrid* mesh, double degrees)
{
  AQM_CHECK(aqmtest::IsValidMesh(aqmtest::FieldString(mesh, "MeshValidity")),
    what << ": " << aqmtest::FieldString(mesh, "MeshValidity"));
  const double c = std::cos(degrees * M_PI / 180.0), s = std::sin(degrees * M_PI / 180.0);
  vtkDataArray* source = mesh->GetPointData()->GetArray("PeriodicSource");
  AQM_CHECK(source, what << ": no PeriodicSource array");
  int images = 0, onFirst = 0;
  for (vtkIdType p = 0; source && p < mesh->GetNumberOfPoints(); ++p)
  {
    const auto x = At(mesh, p);
    const double r = std::hypot(x[0], x[1]);
    // On the side at `degrees`: across it, within 1e-9.
    const bool onImage =
      std::fabs(s * x[0] - c * x[1]) <= 1e-9 && r >= 1.0 - 1e-9 && r <= 2.0 + 1e-9;
    onFirst += std::fabs(x[1]) <= 1e-9 && x[0] >= 1.0 - 1e-9 && x[0] <= 2.0 + 1e-9;
    const vtkIdType from = static_cast<vtkIdType>(source->GetTuple1(p));
    if (!onImage)
    {
      AQM_CHECK(from == -1, what << ": point " << p << " off the side has source " << from);
      continue;
    }
    ++images;
    const auto y = from >= 0 ? At(mesh, from) : std::array<double, 3>{ { 1e9, 1e9, 0 } };
    AQM_CHECK(std::hypot(c * y[0] - s * y[1] - x[0], s * y[0] + c * y[1] - x[1]) <= 1e-9,
      what << ": point " << p << " is not its source " << from << " rotated");
  }
  AQM_CHECK(images == onFirst && images >= 5,
    what << ": " << images << " points on the side at " << degrees << " degrees, " << onFirst
         << " at 0");
}

/// A sector of the annulus of two regions, periodic by a rotation: 1 <= r <= 2 between 0 and 45
/// degrees as 10 x 15 polar quads, region 1 within r = 1.5, region 2 beyond (a rotor's iron and
/// its magnets). Each side is two pieces, one per region, so the links are three corners' (the
/// interface's end among them) and two pieces'.
void RegionsSector()
{
  const int nr = 10, nt = 15;
  std::vector<std::array<double, 3>> pts;
  for (int j = 0; j <= nr; ++j)
  {
    const double r = 1.0 + static_cast<double>(j) / nr;
    for (int i = 0; i <= nt; ++i)
    {
      const double t = M_PI / 4.0 * i / nt;
      pts.push_back(i < nt
          ? std::array<double, 3>{ { r * std::cos(t), r * std::sin(t), 0.0 } }
          : std::array<double, 3>{ { r * std::sqrt(0.5), r * std::sqrt(0.5), 0.0 } });
    }
  }
  auto input = LabelledGrid(pts, nr, nt, [half = nr / 2](int j) { return j < half ? 1 : 2; });
  const double none[2] = { 0.0, 0.0 }, rotation[3] = { 0.0, 0.0, 45.0 };
  const Run run = MeshIt(input, false, none, none, VTK_QUAD, "Region", 0.06, rotation);
  AQM_CHECK(run.Errors.empty(), "regions sector: " << run.Errors);
  AQM_CHECK(run.Mesh->GetCellData()->GetArray("Region"), "regions sector: no Region array");
  CheckRotated("regions sector", run.Mesh, 45.0);
  const auto links = CheckGmshLinks("regions sector", run.Mesh);
  AQM_CHECK(links[0] == 3 && links[1] == 2,
    "regions sector: " << links[0] << " point links and " << links[1] << " curve links");
}

/// A sector of the annulus 1 <= r <= 2 between the angles 0 and 60 degrees (its arcs every 3
/// degrees, its straight sides in four segments, the second the first rotated), periodic by the
/// rotation by 60 degrees about the origin, linear and 9-node: every point of the side at 60
/// degrees has as source the point at its position rotated back, no other point one; the .msh's
/// links (the two corners, the side) rotations by 60 degrees. A rotation about another centre
/// pairs nothing: an error.
void Sector()
{
  std::vector<std::array<double, 3>> pts;
  std::vector<vtkIdType> loop;
  const double c = 0.5, s = std::sqrt(0.75); // 60 degrees
  auto add = [&](double x, double y)
  {
    loop.push_back(static_cast<vtkIdType>(pts.size()));
    pts.push_back({ x, y, 0.0 });
  };
  for (int i = 0; i < 4; ++i)
  {
    add(1.0 + 0.25 * i, 0.0);
  }
  for (int i = 0; i < 20; ++i)
  {
    const double t = M_PI / 3.0 * i / 20;
    add(2.0 * std::cos(t), 2.0 * std::sin(t));
  }
  for (int i = 4; i > 0; --i)
  {
    const double r = 1.0 + 0.25 * i;
    add(c * r, s * r);
  }
  for (int i = 20; i > 0; --i)
  {
    const double t = M_PI / 3.0 * i / 20;
    add(std::cos(t), std::sin(t));
  }
  loop.push_back(loop.front());
  auto input = aqmtest::MakePolyData(pts, {}, { loop });
  const double none[2] = { 0.0, 0.0 }, rotation[3] = { 0.0, 0.0, 60.0 };
  for (const int cellType : { VTK_QUAD, VTK_BIQUADRATIC_QUAD })
  {
    const std::string what =
      std::string("sector") + (cellType == VTK_QUAD ? "" : " (9-node cells)");
    const Run run = MeshIt(input, false, none, none, cellType, nullptr, 0.06, rotation);
    AQM_CHECK(run.Errors.empty(), what << ": " << run.Errors);
    CheckRotated(what, run.Mesh, 60.0);
    const auto links = CheckGmshLinks(what, run.Mesh);
    AQM_CHECK(links[0] == 2 && links[1] == 1,
      what << ": " << links[0] << " point links and " << links[1] << " curve links");
  }
  const double elsewhere[3] = { 0.5, 0.0, 60.0 };
  const Run bad = MeshIt(input, false, none, none, VTK_QUAD, nullptr, 0.06, elsewhere);
  AQM_CHECK(bad.Errors.find("no boundary curve is another moved by the periodic rotation by 60 "
                            "degrees about (0.5, 0)") != std::string::npos,
    "sector, rotated about (0.5, 0): " << bad.Errors);
}

void WriterErrors()
{
  aqm::PlanarCellMesh m;
  m.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  m.Cells = { { 0, 1, 2, 3 } };
  // Too short, an index out of range, a point its own source, a chain (2 -> 1 -> 0), a cycle, a
  // point in no link (without BoundaryCurve the loop is one piece).
  for (const std::vector<int>& source :
    { std::vector<int>{ -1, 0 }, std::vector<int>{ -1, 0, 7, 0 }, std::vector<int>{ -1, 1, 0, 0 },
      std::vector<int>{ -1, 0, 1, -1 }, std::vector<int>{ 1, 0, -1, -1 },
      std::vector<int>{ -1, 0, -1, -1 } })
  {
    m.PeriodicSource = source;
    std::ostringstream out;
    bool threw = false;
    try
    {
      aqm::WriteGmsh(m, out);
    }
    catch (const aqm::InputError& e)
    {
      threw = std::string(e.what()).find("PeriodicSource") != std::string::npos;
    }
    AQM_CHECK(threw && out.str().empty(), "a bad PeriodicSource array written or a wrong error");
  }
}
}

int main(int argc, char* argv[])
{
  vtkSMPTools::SetBackend("STDThread");
  if (argc < 2)
  {
    std::cerr << "usage: TestPeriodic DATA_DIR\n";
    return 2;
  }
  Channel(argv[1]);
  Materials(argv[1]);
  Laminate();
  UnitCell();
  TwoHoles();
  Sector();
  RegionsSector();
  WriterErrors();
  return aqmtest::Finish("TestPeriodic");
}
