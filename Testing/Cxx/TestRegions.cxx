// Material interfaces (vtkAnisotropicQuadMesher's RegionArray, Filters/Core/aqmRegions.h) on the
// bundled four-region case (Data/materials.vtp: a half disk on the bottom side, a slanted
// interface meeting the top and the bottom, a disk inside, its interface closed and smooth). Each
// output, measured against the input's polygons: valid (the mesher's check), no two points at one
// place (the interfaces welded), every quad's corners in or on its region's polygon and its
// centroid inside it, every interface point where an interface meets the boundary a node, the edges
// between two regions' quads on the interfaces and as long as them (to the chords' error on the
// arc), the regions' areas, the quality targets, the same mesh twice; one label everywhere gives
// the mesh without regions, point for point; the quad-dominant mode and 9-node cells keep the
// labels; bad region arrays are errors with empty output. Random grids of labelled squares
// (RandomGrids) follow. Usage: TestRegions DATA_DIR [RUNS [SEED]]
#include "aqmTest.h"

#include "vtkAnisotropicQuadMesher.h"

#include "vtkBiQuadraticQuad.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace
{
using P2 = std::array<double, 2>;

vtkSmartPointer<vtkUnstructuredGrid> Mesh(vtkPolyData* input, const char* regions,
  std::string& errors, int mode = vtkAnisotropicQuadMesher::ALL_QUAD, int cellType = VTK_QUAD)
{
  vtkNew<vtkAnisotropicQuadMesher> mesher;
  aqmtest::ErrorCapture capture(mesher);
  mesher->SetInputData(input);
  mesher->SetMetricMode(vtkAnisotropicQuadMesher::DIRECTION_SIZE_ASPECT);
  mesher->SetDirectionArray("X2");
  mesher->SetSizeArray("BaseSize");
  mesher->SetAspectRatioArray("AspectRatio");
  mesher->SetRegionArray(regions);
  mesher->SetOutputMode(mode);
  mesher->SetOutputCellType(cellType);
  mesher->Update();
  errors = capture.Text;
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(mesher->GetOutput());
  return out;
}

double SegmentDistance(P2 p, P2 a, P2 b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0.0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0.0;
  t = std::max(0.0, std::min(1.0, t));
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

double PolygonArea(const std::vector<P2>& poly)
{
  double a = 0.0;
  for (size_t k = 0; k < poly.size(); ++k)
  {
    const P2 p = poly[k], q = poly[(k + 1) % poly.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

/// Even-odd test, and the distance to the polygon's boundary.
bool InPolygon(P2 p, const std::vector<P2>& poly)
{
  bool in = false;
  for (size_t k = 0, j = poly.size() - 1; k < poly.size(); j = k++)
  {
    const P2 a = poly[k], b = poly[j];
    if ((a[1] > p[1]) != (b[1] > p[1]) &&
      p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0])
    {
      in = !in;
    }
  }
  return in;
}

double ToPolygon(P2 p, const std::vector<P2>& poly)
{
  double d = 1e300;
  for (size_t k = 0; k < poly.size(); ++k)
  {
    d = std::min(d, SegmentDistance(p, poly[k], poly[(k + 1) % poly.size()]));
  }
  return d;
}

/// A region: its polygons.
using Region = std::vector<std::vector<P2>>;

bool InRegion(P2 p, const Region& r)
{
  return std::any_of(
    r.begin(), r.end(), [p](const std::vector<P2>& poly) { return InPolygon(p, poly); });
}

double ToRegion(P2 p, const Region& r)
{
  double d = 1e300;
  for (const auto& poly : r)
  {
    d = std::min(d, ToPolygon(p, poly));
  }
  return d;
}

double RegionArea(const Region& r)
{
  double a = 0.0;
  for (const auto& poly : r)
  {
    a += std::fabs(PolygonArea(poly));
  }
  return a;
}

struct Input
{
  std::map<int, Region> Polygons; ///< by label
  /// The interfaces: input edges in two polygons of different labels.
  std::vector<std::array<P2, 2>> Interfaces;
  std::vector<P2> Junctions; ///< interface points on the outer boundary
};

Input ReadInput(vtkPolyData* pd)
{
  Input in;
  auto* labels = pd->GetCellData()->GetArray("Region");
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<int>> edges;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    pd->GetCellPoints(c, ids);
    const int label = static_cast<int>(labels->GetTuple1(c));
    in.Polygons[label].emplace_back();
    std::vector<P2>& poly = in.Polygons[label].back();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double x[3];
      pd->GetPoint(ids->GetId(k), x);
      poly.push_back({ x[0], x[1] });
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % ids->GetNumberOfIds());
      edges[{ std::min(a, b), std::max(a, b) }].push_back(label);
    }
  }
  std::map<vtkIdType, int> interfaceDegree, boundaryDegree;
  for (const auto& [e, ls] : edges)
  {
    double x[3], y[3];
    pd->GetPoint(e.first, x);
    pd->GetPoint(e.second, y);
    if (ls.size() == 2 && ls[0] != ls[1])
    {
      in.Interfaces.push_back({ P2{ x[0], x[1] }, P2{ y[0], y[1] } });
      ++interfaceDegree[e.first];
      ++interfaceDegree[e.second];
    }
    else if (ls.size() == 1)
    {
      ++boundaryDegree[e.first];
      ++boundaryDegree[e.second];
    }
  }
  for (const auto& [v, n] : interfaceDegree)
  {
    if (boundaryDegree.count(v))
    {
      double x[3];
      pd->GetPoint(v, x);
      in.Junctions.push_back({ x[0], x[1] });
    }
  }
  return in;
}

P2 PointOf(vtkUnstructuredGrid* g, vtkIdType i)
{
  double x[3];
  g->GetPoint(i, x);
  return { x[0], x[1] };
}

/// The checks of one mesh against the input; `where` names the run. A region's area is within
/// its polygon's to its interfaces' chords' slack, and the edges between regions at least
/// `shortest` times the interfaces' length (chords of the arcs).
void CheckAgainstInput(
  vtkUnstructuredGrid* g, const Input& in, const std::string& where, double shortest = 0.99)
{
  const double tol = 1e-7; // the domain is 200 x 100
  auto* region = vtkIntArray::SafeDownCast(g->GetCellData()->GetArray("Region"));
  AQM_CHECK(region && region->GetNumberOfValues() == g->GetNumberOfCells(),
    where << ": a Region value per cell");
  if (!region)
  {
    return;
  }
  // Points: none twice.
  std::vector<std::pair<P2, vtkIdType>> sorted;
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i)
  {
    sorted.push_back({ PointOf(g, i), i });
  }
  std::sort(sorted.begin(), sorted.end());
  int twice = 0;
  for (size_t i = 0; i < sorted.size(); ++i)
  {
    for (size_t j = i + 1; j < sorted.size() && sorted[j].first[0] - sorted[i].first[0] <= tol; ++j)
    {
      twice += std::hypot(sorted[j].first[0] - sorted[i].first[0],
                 sorted[j].first[1] - sorted[i].first[1]) <= tol;
    }
  }
  AQM_CHECK(twice == 0, where << ": " << twice << " pairs of points at one place (not welded)");
  // Cells in their regions; areas per region; the edges between regions.
  std::map<int, double> area;
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<int>> edges;
  int outside = 0, cornersOut = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
  {
    const int label = region->GetValue(c);
    const auto poly = in.Polygons.find(label);
    AQM_CHECK(poly != in.Polygons.end(), where << ": cell " << c << " has label " << label);
    if (poly == in.Polygons.end())
    {
      continue;
    }
    g->GetCellPoints(c, ids);
    const vtkIdType n = g->GetCellType(c) == VTK_TRIANGLE ? 3 : 4; // the corners come first
    std::vector<P2> cell;
    P2 centroid{ 0.0, 0.0 };
    for (vtkIdType k = 0; k < n; ++k)
    {
      const P2 p = PointOf(g, ids->GetId(k));
      cell.push_back(p);
      centroid[0] += p[0] / n;
      centroid[1] += p[1] / n;
      cornersOut += !InRegion(p, poly->second) && ToRegion(p, poly->second) > tol;
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % n);
      edges[{ std::min(a, b), std::max(a, b) }].push_back(label);
    }
    outside += !InRegion(centroid, poly->second);
    area[label] += PolygonArea(cell);
  }
  AQM_CHECK(outside == 0, where << ": " << outside << " cells' centroids outside their region");
  AQM_CHECK(cornersOut == 0, where << ": " << cornersOut << " corners outside their cell's region");
  // The edges between two regions lie on the interfaces and cover them. Each is a chord of its
  // interface: the area between them, on one region's side or the other's, is at most its length
  // times the largest distance of the interface's points between its ends from it (its slack).
  double between = 0.0, interfaceLength = 0.0;
  int off = 0;
  std::map<int, double> slack;
  for (const auto& [e, ls] : edges)
  {
    if (ls.size() != 2 || ls[0] == ls[1])
    {
      continue;
    }
    const P2 a = PointOf(g, e.first), b = PointOf(g, e.second);
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    between += length;
    for (const P2& p : { a, b })
    {
      double d = 1e300;
      for (const auto& s : in.Interfaces)
      {
        d = std::min(d, SegmentDistance(p, s[0], s[1]));
      }
      off += d > tol;
    }
    double sag = 0.0;
    for (const auto& s : in.Interfaces)
    {
      const P2 p = s[0];
      const double t =
        ((p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])) / (length * length);
      const double d = SegmentDistance(p, a, b);
      if (t > 0.0 && t < 1.0 && d < 0.5 * length)
      {
        sag = std::max(sag, d);
      }
    }
    slack[ls[0]] += length * sag;
    slack[ls[1]] += length * sag;
  }
  double total = 0.0;
  for (const auto& [label, poly] : in.Polygons)
  {
    const double want = RegionArea(poly);
    total += area[label];
    AQM_CHECK(std::fabs(area[label] - want) <= slack[label] + 1e-9 * want,
      where << ": region " << label << " has area " << area[label] << " for " << want
            << " (its interfaces' chords allow " << slack[label] << ")");
  }
  AQM_CHECK(std::fabs(total - 20000.0) <= 1e-6 * 20000.0, where << ": area " << total);
  for (const auto& s : in.Interfaces)
  {
    interfaceLength += std::hypot(s[1][0] - s[0][0], s[1][1] - s[0][1]);
  }
  AQM_CHECK(off == 0, where << ": " << off << " ends of edges between regions off the interfaces");
  AQM_CHECK(between <= interfaceLength * (1.0 + 1e-9) && between >= shortest * interfaceLength,
    where << ": the edges between regions are " << between << " long, the interfaces "
          << interfaceLength);
  for (const P2& j : in.Junctions)
  {
    bool found = false;
    for (vtkIdType i = 0; i < g->GetNumberOfPoints() && !found; ++i)
    {
      const P2 p = PointOf(g, i);
      found = std::hypot(p[0] - j[0], p[1] - j[1]) <= tol;
    }
    AQM_CHECK(found,
      where << ": no node where an interface meets the boundary at (" << j[0] << ", " << j[1]
            << ")");
  }
}

/// Random inputs: a grid of nx x ny unit squares (polygons), each labelled by the nearest of a few
/// random seeds (regions that wind, meet three at a point, enclose others, or touch at a corner,
/// which is an error), a random uniform metric. Each must give a valid mesh whose cells lie in
/// cells of their label, whose regions' areas are their squares' (the interfaces are straight
/// between grid points, their turns corners), and whose edges between regions lie on grid lines
/// between squares of those labels; or an error with empty output. Returns the meshes made.
int RandomGrids(int count, uint64_t seed)
{
  aqmtest::Random random(seed);
  int meshed = 0;
  for (int run = 0; run < count; ++run)
  {
    const int nx = random.Integer(3, 8), ny = random.Integer(3, 8), seeds = random.Integer(2, 4);
    std::vector<P2> centres;
    for (int k = 0; k < seeds; ++k)
    {
      centres.push_back({ random.Uniform(0.0, nx), random.Uniform(0.0, ny) });
    }
    std::vector<std::array<double, 3>> pts;
    for (int j = 0; j <= ny; ++j)
    {
      for (int i = 0; i <= nx; ++i)
      {
        pts.push_back({ double(i), double(j), 0.0 });
      }
    }
    std::vector<std::vector<vtkIdType>> quads;
    std::vector<int> label(static_cast<size_t>(nx * ny));
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        const vtkIdType a = j * (nx + 1) + i;
        quads.push_back({ a, a + 1, a + nx + 2, a + nx + 1 });
        int best = 0;
        for (int k = 1; k < seeds; ++k)
        {
          auto d = [&](int q)
          { return std::hypot(i + 0.5 - centres[q][0], j + 0.5 - centres[q][1]); };
          best = d(k) < d(best) ? k : best;
        }
        label[static_cast<size_t>(j * nx + i)] = 10 * best - 5;
      }
    }
    auto input = aqmtest::MakePolyData(pts, quads, {});
    vtkNew<vtkIntArray> region;
    region->SetName("Region");
    for (int l : label)
    {
      region->InsertNextValue(l);
    }
    input->GetCellData()->AddArray(region);
    vtkNew<vtkAnisotropicQuadMesher> mesher;
    aqmtest::ErrorCapture capture(mesher);
    mesher->SetInputData(input);
    mesher->SetRegionArray("Region");
    mesher->SetUniformSize(random.Uniform(0.15, 0.45));
    mesher->SetUniformAspectRatio(random.Uniform(1.0, 4.0));
    mesher->SetUniformAngle(random.Uniform(0.0, 180.0));
    mesher->Update();
    vtkUnstructuredGrid* g = mesher->GetOutput();
    const std::string where = "random grid " + std::to_string(run) + " (" + std::to_string(nx) +
      " x " + std::to_string(ny) + ", " + std::to_string(seeds) + " seeds)";
    if (!capture.Text.empty())
    {
      // The one error expected: a region's squares meeting at a corner only.
      AQM_CHECK(g->GetNumberOfCells() == 0 &&
          capture.Text.find("branches or touches itself") != std::string::npos,
        where << ": " << capture.Text);
      std::cout << where << ": error: " << capture.Text.substr(0, 160) << "\n";
      continue;
    }
    ++meshed;
    AQM_CHECK(aqmtest::IsValidMesh(aqmtest::FieldString(g, "MeshValidity")),
      where << ": " << aqmtest::FieldString(g, "MeshValidity"));
    auto* out = vtkIntArray::SafeDownCast(g->GetCellData()->GetArray("Region"));
    AQM_CHECK(out && out->GetNumberOfValues() == g->GetNumberOfCells(), where << ": Region");
    if (!out)
    {
      continue;
    }
    const double tol = 1e-9;
    // The labels of the squares at a point (one inside a square, up to four at a grid point).
    auto labelsAt = [&](P2 p)
    {
      std::set<int> at;
      for (int j = 0; j < ny; ++j)
      {
        for (int i = 0; i < nx; ++i)
        {
          if (p[0] >= i - tol && p[0] <= i + 1 + tol && p[1] >= j - tol && p[1] <= j + 1 + tol)
          {
            at.insert(label[static_cast<size_t>(j * nx + i)]);
          }
        }
      }
      return at;
    };
    std::map<int, double> area, want;
    for (int l : label)
    {
      want[l] += 1.0;
    }
    std::map<std::pair<vtkIdType, vtkIdType>, std::vector<int>> edges;
    int misplaced = 0;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
    {
      g->GetCellPoints(c, ids);
      std::vector<P2> cell;
      P2 centroid{ 0.0, 0.0 };
      for (vtkIdType k = 0; k < 4; ++k)
      {
        cell.push_back(PointOf(g, ids->GetId(k)));
        centroid[0] += cell.back()[0] / 4;
        centroid[1] += cell.back()[1] / 4;
        misplaced += labelsAt(cell.back()).count(out->GetValue(c)) == 0;
        const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 4);
        edges[{ std::min(a, b), std::max(a, b) }].push_back(out->GetValue(c));
      }
      misplaced += labelsAt(centroid).count(out->GetValue(c)) == 0;
      area[out->GetValue(c)] += PolygonArea(cell);
    }
    AQM_CHECK(misplaced == 0,
      where << ": " << misplaced << " corners or centroids in no square "
            << "of their cell's label");
    for (const auto& [l, a] : want)
    {
      AQM_CHECK(std::fabs(area[l] - a) <= 1e-9 * nx * ny,
        where << ": region " << l << " has area " << area[l] << " for " << a);
    }
    int offGrid = 0;
    for (const auto& [e, ls] : edges)
    {
      if (ls.size() == 2 && ls[0] != ls[1])
      {
        const P2 a = PointOf(g, e.first), b = PointOf(g, e.second);
        const P2 m{ 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]) };
        const bool onLine =
          std::fabs(m[0] - std::round(m[0])) <= tol || std::fabs(m[1] - std::round(m[1])) <= tol;
        const std::set<int> at = labelsAt(m);
        offGrid += !onLine || !at.count(ls[0]) || !at.count(ls[1]);
      }
    }
    AQM_CHECK(offGrid == 0,
      where << ": " << offGrid << " edges between regions off the squares' "
            << "sides between those regions");
  }
  return meshed;
}

/// A solid cylinder (region 2, radius 0.5) in a fluid annulus (region 1, out to 2) with a
/// wall-resolved layer on both sides of the interface, as in conjugate heat transfer: normal
/// size 1e-3 + 0.1 d at distance d from the circle, tangential 0.05 + 0.02 d (aspect ratio 50
/// at it), given at the points of a polar background mesh (200 around). Without the limit along
/// the curved interface its thin cells fold (136 quads not convex, an error); with it, valid, each
/// cell on its side of the circle, the interface's nodes on the circle's polygon, and the limit
/// reported (CurvatureLimit's LimitedVertices).
void SolidCylinder()
{
  const double radius = 0.5, outer = 2.0;
  const int n = 200;
  auto law = [&](double r)
  {
    const double d = std::fabs(r - radius);
    const double ht = 0.05 + 0.02 * d;
    return std::array<double, 2>{ std::min(1e-3 + 0.1 * d, ht), ht };
  };
  std::vector<double> radii = { radius };
  while (radii.back() < outer)
  {
    radii.push_back(std::min(outer, radii.back() + law(radii.back())[0]));
  }
  std::vector<double> inner = { radius };
  while (inner.back() > 0.08)
  {
    inner.push_back(std::max(0.05, inner.back() - law(inner.back())[0]));
  }
  std::vector<double> all(inner.rbegin(), inner.rend() - 1);
  all.insert(all.end(), radii.begin(), radii.end());
  std::vector<std::array<double, 3>> pts = { { 0.0, 0.0, 0.0 } };
  for (double r : all)
  {
    for (int k = 0; k < n; ++k)
    {
      const double t = 2.0 * M_PI * k / n;
      pts.push_back({ r * std::cos(t), r * std::sin(t), 0.0 });
    }
  }
  std::vector<std::vector<vtkIdType>> cells;
  std::vector<int> labels;
  for (int k = 0; k < n; ++k)
  {
    cells.push_back({ 0, 1 + k, 1 + (k + 1) % n });
    labels.push_back(2);
  }
  const size_t inside = inner.size() - 1;
  for (size_t i = 0; i + 1 < all.size(); ++i)
  {
    for (int k = 0; k < n; ++k)
    {
      const vtkIdType a = 1 + static_cast<vtkIdType>(i) * n + k,
                      b = 1 + static_cast<vtkIdType>(i) * n + (k + 1) % n;
      cells.push_back({ a, b, b + n, a + n });
      labels.push_back(i < inside ? 2 : 1);
    }
  }
  auto input = aqmtest::MakePolyData(pts, cells, {});
  vtkNew<vtkIntArray> region;
  region->SetName("Region");
  vtkNew<vtkDoubleArray> metric;
  metric->SetName("Metric");
  metric->SetNumberOfComponents(9);
  for (int l : labels)
  {
    region->InsertNextValue(l);
  }
  for (const auto& p : pts)
  {
    const double r = std::hypot(p[0], p[1]);
    const auto h = law(r);
    const double c = r > 0.0 ? p[0] / r : 1.0, sn = r > 0.0 ? p[1] / r : 0.0;
    // M = e2 e2^T / hn^2 + e1 e1^T / ht^2, e2 the radial direction.
    const double a = 1.0 / (h[0] * h[0]), b = 1.0 / (h[1] * h[1]);
    const double xx = a * c * c + b * sn * sn, yy = a * sn * sn + b * c * c, xy = (a - b) * c * sn;
    const double t[9] = { xx, xy, 0.0, xy, yy, 0.0, 0.0, 0.0, 1.0 };
    metric->InsertNextTuple(t);
  }
  input->GetCellData()->AddArray(region);
  input->GetPointData()->AddArray(metric);
  vtkNew<vtkAnisotropicQuadMesher> mesher;
  aqmtest::ErrorCapture capture(mesher);
  mesher->SetInputData(input);
  mesher->SetMetricMode(vtkAnisotropicQuadMesher::TENSOR);
  mesher->SetTensorArray("Metric");
  mesher->SetRegionArray("Region");
  mesher->Update();
  vtkUnstructuredGrid* g = mesher->GetOutput();
  AQM_CHECK(
    capture.Text.empty() && g->GetNumberOfCells() > 5000, "solid cylinder: " << capture.Text);
  auto* out = vtkIntArray::SafeDownCast(g->GetCellData()->GetArray("Region"));
  AQM_CHECK(out, "solid cylinder: no Region array");
  if (!out)
  {
    return;
  }
  // The circle's polygon: a point is on it when its distance to the nearest side is tiny.
  auto toCircle = [&](P2 p)
  {
    const double t = std::atan2(p[1], p[0]);
    const int k = static_cast<int>(std::floor((t < 0.0 ? t + 2.0 * M_PI : t) / (2.0 * M_PI) * n));
    double d = 1e300;
    for (int j = k - 1; j <= k + 1; ++j)
    {
      const double t0 = 2.0 * M_PI * j / n, t1 = 2.0 * M_PI * (j + 1) / n;
      d = std::min(d,
        SegmentDistance(p, { radius * std::cos(t0), radius * std::sin(t0) },
          { radius * std::cos(t1), radius * std::sin(t1) }));
    }
    return d;
  };
  int wrongSide = 0, offCircle = 0, interfaceEdges = 0;
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<int>> edges;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
  {
    g->GetCellPoints(c, ids);
    P2 centroid{ 0.0, 0.0 };
    for (vtkIdType k = 0; k < 4; ++k)
    {
      const P2 p = PointOf(g, ids->GetId(k));
      centroid[0] += p[0] / 4;
      centroid[1] += p[1] / 4;
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 4);
      edges[{ std::min(a, b), std::max(a, b) }].push_back(out->GetValue(c));
    }
    wrongSide += (std::hypot(centroid[0], centroid[1]) < radius) != (out->GetValue(c) == 2);
  }
  for (const auto& [e, ls] : edges)
  {
    if (ls.size() == 2 && ls[0] != ls[1])
    {
      ++interfaceEdges;
      offCircle += toCircle(PointOf(g, e.first)) > 1e-9 || toCircle(PointOf(g, e.second)) > 1e-9;
    }
  }
  const std::string limit = aqmtest::FieldString(g, "CurvatureLimit");
  std::cout << "solid cylinder: " << g->GetNumberOfCells() << " quads, " << interfaceEdges
            << " interface edges, metric SJ min "
            << aqmtest::JsonNumber(aqmtest::FieldString(g, "MeshQuality"), "MetricJacobianMin")
            << ", limit " << limit << "\n";
  AQM_CHECK(aqmtest::IsValidMesh(aqmtest::FieldString(g, "MeshValidity")) && wrongSide == 0 &&
      offCircle == 0 && interfaceEdges >= n / 2,
    "solid cylinder: " << wrongSide << " cells on the wrong side, " << offCircle
                       << " interface edges off the circle, " << interfaceEdges << " in all");
  AQM_CHECK(aqmtest::JsonNumber(limit, "LimitedVertices") > 0 &&
      aqmtest::JsonNumber(aqmtest::FieldString(g, "MeshQuality"), "MetricJacobianMin") >= 0.3,
    "solid cylinder: the limit along the interface " << limit);
}

}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestRegions DATA_DIR\n";
    return 2;
  }
  const auto input = aqmtest::ReadCase(argv[1], "materials.vtp");
  const Input in = ReadInput(input);
  AQM_CHECK(in.Polygons.size() == 4 && in.Junctions.size() == 4,
    "the input: " << in.Polygons.size() << " regions, " << in.Junctions.size() << " junctions");

  std::string errors;
  const auto mesh = Mesh(input, "Region", errors);
  AQM_CHECK(errors.empty(), "materials: " << errors);
  AQM_CHECK(aqmtest::IsValidMesh(aqmtest::FieldString(mesh, "MeshValidity")),
    "materials: " << aqmtest::FieldString(mesh, "MeshValidity"));
  int notQuads = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    notQuads += mesh->GetCellType(c) != VTK_QUAD;
  }
  AQM_CHECK(
    mesh->GetNumberOfCells() > 0 && notQuads == 0, "materials: " << notQuads << " not quads");
  CheckAgainstInput(mesh, in, "materials");
  const std::string quality = aqmtest::FieldString(mesh, "MeshQuality");
  const double band = aqmtest::JsonNumber(quality, "EdgesInBand"),
               sj = aqmtest::JsonNumber(quality, "MetricJacobianMin"),
               count = aqmtest::JsonNumber(quality, "ElementsOverMetricArea"),
               median = aqmtest::JsonNumber(quality, "AlignmentMedian");
  std::cout << "materials: " << mesh->GetNumberOfCells() << " quads, band " << band
            << ", metric SJ min " << sj << ", elements / metric area " << count
            << ", alignment median " << median << "\n";
  AQM_CHECK(band >= 0.9 && sj >= 0.3 && count >= 0.85 && count <= 1.15 && median <= 3.0,
    "materials: the quality targets: " << quality);

  // The same mesh again.
  const auto again = Mesh(input, "Region", errors);
  AQM_CHECK(aqmtest::SamePoints(mesh, again), "materials: a second run differs");

  // One label everywhere: the mesh without regions, point for point.
  {
    vtkNew<vtkPolyData> one;
    one->DeepCopy(input);
    vtkNew<vtkIntArray> same;
    same->SetName("Same");
    same->SetNumberOfValues(one->GetNumberOfCells());
    same->FillValue(7);
    one->GetCellData()->AddArray(same);
    const auto plain = Mesh(one, nullptr, errors);
    const auto single = Mesh(one, "Same", errors);
    AQM_CHECK(aqmtest::SamePoints(plain, single), "one region: not the mesh without regions");
    auto* labels = vtkIntArray::SafeDownCast(single->GetCellData()->GetArray("Region"));
    AQM_CHECK(labels && labels->GetValueRange()[0] == 7 && labels->GetValueRange()[1] == 7,
      "one region: its label on every cell");
    AQM_CHECK(!plain->GetCellData()->GetArray("Region"), "no regions: no Region array");
  }

  // The quad-dominant mode and 9-node cells.
  {
    const auto dominant =
      Mesh(input, "Region", errors, vtkAnisotropicQuadMesher::QUAD_DOMINANT, VTK_QUAD);
    AQM_CHECK(errors.empty() && dominant->GetNumberOfCells() > 0, "quad-dominant: " << errors);
    // Its cells are twice as long: their chords fall shorter of the arcs.
    CheckAgainstInput(dominant, in, "quad-dominant", 0.98);
    const auto nine =
      Mesh(input, "Region", errors, vtkAnisotropicQuadMesher::ALL_QUAD, VTK_BIQUADRATIC_QUAD);
    // The same cells as the linear mesh, or, where cells with two sides along an arc fold once
    // those sides are curved (a corner of 180 degrees), a mesh made again with the limit along
    // curved walls and interfaces lowered, as the warning says.
    const bool retried = errors.find("quadratic cells folded at the boundary") != std::string::npos;
    std::cout << "quad9: " << nine->GetNumberOfCells() << " cells"
              << (retried ? ", made again with a lower limit along curved walls" : "") << "\n";
    // Made again: the warning alone, and more cells (shorter along the curved walls).
    AQM_CHECK(nine->GetNumberOfCells() > 0 &&
        (retried ? errors.find("ERROR") == std::string::npos &&
              nine->GetNumberOfCells() > mesh->GetNumberOfCells()
                 : errors.empty() && nine->GetNumberOfCells() == mesh->GetNumberOfCells()),
      "quad9: " << errors);
    CheckAgainstInput(nine, in, "quad9");
    // The Jacobian positive on a 7 x 7 grid of every cell, by VTK's shape functions.
    int folded = 0;
    {
      vtkNew<vtkBiQuadraticQuad> shape;
      vtkNew<vtkIdList> cell;
      for (vtkIdType c = 0; c < nine->GetNumberOfCells(); ++c)
      {
        nine->GetCellPoints(c, cell);
        bool positive = cell->GetNumberOfIds() == 9;
        for (int i = 0; i <= 6 && positive; ++i)
        {
          for (int j = 0; j <= 6 && positive; ++j)
          {
            const double pc[3] = { i / 6.0, j / 6.0, 0.0 };
            double d[18];
            shape->InterpolateDerivs(pc, d);
            double xr = 0.0, yr = 0.0, xs = 0.0, ys = 0.0;
            for (int k = 0; k < 9; ++k)
            {
              const P2 x = PointOf(nine, cell->GetId(k));
              xr += d[k] * x[0];
              yr += d[k] * x[1];
              xs += d[9 + k] * x[0];
              ys += d[9 + k] * x[1];
            }
            positive = xr * ys - yr * xs > 0.0;
          }
        }
        folded += !positive;
      }
    }
    AQM_CHECK(folded == 0, "quad9: " << folded << " cells whose Jacobian is not positive");
    // The middle nodes of the edges between regions lie on the interfaces, off the chords on
    // the arcs.
    std::map<std::pair<vtkIdType, vtkIdType>, std::vector<std::pair<int, vtkIdType>>> at;
    auto* labels = vtkIntArray::SafeDownCast(nine->GetCellData()->GetArray("Region"));
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; labels && c < nine->GetNumberOfCells(); ++c)
    {
      nine->GetCellPoints(c, ids);
      for (int k = 0; k < 4 && ids->GetNumberOfIds() == 9; ++k)
      {
        const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 4);
        at[{ std::min(a, b), std::max(a, b) }].push_back(
          { labels->GetValue(c), ids->GetId(4 + k) });
      }
    }
    int middles = 0, offInterface = 0, offChord = 0;
    for (const auto& [e, uses] : at)
    {
      if (uses.size() != 2 || uses[0].first == uses[1].first)
      {
        continue;
      }
      ++middles;
      const P2 m = PointOf(nine, uses[0].second);
      double d = 1e300;
      for (const auto& s : in.Interfaces)
      {
        d = std::min(d, SegmentDistance(m, s[0], s[1]));
      }
      offInterface += d > 1e-7;
      offChord += SegmentDistance(m, PointOf(nine, e.first), PointOf(nine, e.second)) > 1e-6;
    }
    std::cout << "quad9: " << middles << " middle nodes on interfaces, " << offChord
              << " off their chords\n";
    AQM_CHECK(middles > 50 && offInterface == 0 && offChord > 10,
      "quad9: " << offInterface << " of " << middles << " interface edges' middle nodes off the "
                << "interface, " << offChord << " off their chords");
  }

  // Bad region arrays: an error naming the problem, empty output.
  {
    auto bad = [&](vtkPolyData* pd, const char* name, const std::string& says)
    {
      const auto out = Mesh(pd, name, errors);
      AQM_CHECK(errors.find(says) != std::string::npos && out->GetNumberOfCells() == 0,
        "bad regions (" << says << "): " << errors << ", " << out->GetNumberOfCells() << " cells");
    };
    bad(input, "Nope", "no cell array \"Nope\"");
    vtkNew<vtkPolyData> twoComponents;
    twoComponents->DeepCopy(input);
    vtkNew<vtkDoubleArray> pair;
    pair->SetName("Pair");
    pair->SetNumberOfComponents(2);
    pair->SetNumberOfTuples(twoComponents->GetNumberOfCells());
    pair->Fill(1.0);
    twoComponents->GetCellData()->AddArray(pair);
    bad(twoComponents, "Pair", "has 2 components");
    vtkNew<vtkPolyData> fraction;
    fraction->DeepCopy(input);
    vtkNew<vtkDoubleArray> half;
    half->SetName("Half");
    half->SetNumberOfValues(fraction->GetNumberOfCells());
    half->Fill(1.0);
    half->SetValue(1, 1.5);
    fraction->GetCellData()->AddArray(half);
    bad(fraction, "Half", "not a whole number");
    vtkNew<vtkPolyData> loops;
    loops->DeepCopy(aqmtest::ReadCase(argv[1], "fig11_domain.vtp"));
    vtkNew<vtkIntArray> lineLabels;
    lineLabels->SetName("Region");
    lineLabels->SetNumberOfValues(loops->GetNumberOfCells());
    lineLabels->FillValue(1);
    loops->GetCellData()->AddArray(lineLabels);
    bad(loops, "Region", "need a domain of polygonal cells");
    // The node limit counts the whole mesh's nodes, not each region's (about 240 in all, the
    // largest region's about 130).
    vtkNew<vtkAnisotropicQuadMesher> limited;
    aqmtest::ErrorCapture capture(limited);
    limited->SetInputData(input);
    limited->SetRegionArray("Region");
    limited->SetMetricMode(vtkAnisotropicQuadMesher::DIRECTION_SIZE_ASPECT);
    limited->SetDirectionArray("X2");
    limited->SetSizeArray("BaseSize");
    limited->SetAspectRatioArray("AspectRatio");
    limited->SetMaximumNumberOfNodes(200);
    limited->Update();
    AQM_CHECK(capture.Text.find("more than the limit of 200") != std::string::npos &&
        limited->GetOutput()->GetNumberOfCells() == 0,
      "the node limit with regions: " << capture.Text);
  }
  SolidCylinder();
  const int runs = argc > 2 ? std::atoi(argv[2]) : 30;
  const int meshed = RandomGrids(runs, argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1);
  std::cout << "random grids: " << meshed << " of " << runs << " meshed\n";
  AQM_CHECK(2 * meshed >= runs, "random grids: " << meshed << " of " << runs << " meshed");
  return aqmtest::Finish("TestRegions");
}
