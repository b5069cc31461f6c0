// A metric given at scattered points (closed loops with vertex cells): the Laplacian smoothing on a
// grid (the paper's section 4.3, the default) against linear interpolation over the points'
// Delaunay triangulation (InterpolateScatteredMetric): the data exact, points on the boundary or
// at a loop's point skipped, and a wall-resolved layer that the grid cannot resolve.
#include "Core/aqmMeshCheck.h"
#include "Core/aqmQuadMesher.h"
#include "aqmBundledCases.h"
#include "aqmTest.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <functional>

using namespace aqm;

namespace
{
/// Loops (each closed) and vertex points, with the tensor law(x, y) at every point ("Metric").
vtkSmartPointer<vtkPolyData> Scattered(const std::vector<std::vector<Vec2>>& loops,
  const std::vector<Vec2>& verts, const std::function<Metric(Vec2)>& law)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> m;
  m->SetName("Metric");
  m->SetNumberOfComponents(9);
  vtkNew<vtkCellArray> lines, vertices;
  auto add = [&](Vec2 p)
  {
    const Metric t = law(p);
    const double v[9] = { t.xx, t.xy, 0, t.xy, t.yy, 0, 0, 0, 1 };
    m->InsertNextTuple(v);
    return points->InsertNextPoint(p.x, p.y, 0.0);
  };
  for (const auto& l : loops)
  {
    std::vector<vtkIdType> ids;
    for (const Vec2& p : l)
    {
      ids.push_back(add(p));
    }
    ids.push_back(ids.front());
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  for (const Vec2& p : verts)
  {
    const vtkIdType id = add(p);
    vertices->InsertNextCell(1, &id);
  }
  pd->SetPoints(points);
  pd->SetLines(lines);
  pd->SetVerts(vertices);
  pd->GetPointData()->AddArray(m);
  return pd;
}

std::vector<Vec2> Circle(double r, int n)
{
  std::vector<Vec2> l;
  for (int k = 0; k < n; ++k)
  {
    l.push_back({ r * std::cos(2 * M_PI * k / n), r * std::sin(2 * M_PI * k / n) });
  }
  return l;
}

double RelativeError(const Metric& a, const Metric& b)
{
  const double d = std::fabs(a.xx - b.xx) + 2 * std::fabs(a.xy - b.xy) + std::fabs(a.yy - b.yy);
  return d / (std::fabs(b.xx) + std::fabs(b.yy));
}

MetricOptions Options(bool interpolate)
{
  MetricOptions mo = aqmcases::Options(1);
  mo.InterpolateScattered = interpolate;
  return mo;
}
}

int main()
{
  // Exact at the data: a size growing across a square, aspect 3 at 30 degrees, at the corners,
  // along the sides and at 49 interior points (plus one at a loop's point and one on a side, both
  // skipped by the interpolation, and one outside).
  {
    const std::vector<Vec2> square{ { 0, 0 }, { 5, 0 }, { 10, 0 }, { 10, 5 }, { 10, 10 }, { 5, 10 },
      { 0, 10 }, { 0, 5 } };
    std::vector<Vec2> verts;
    for (int j = 1; j <= 7; ++j)
    {
      for (int i = 1; i <= 7; ++i)
      {
        verts.push_back({ 1.25 * i + 0.1 * j, 1.25 * j });
      }
    }
    verts.push_back({ 10, 10 }); // a loop's point
    verts.push_back({ 2.5, 0 }); // on the boundary
    verts.push_back({ 12, 5 });  // outside: triangulated, then left out with the outside
    auto law = [](Vec2 p) {
      return FromDirectionSizeAspect({ -0.5, std::sqrt(0.75) }, 0.2 + 0.1 * p.x, 3.0);
    };
    auto pd = Scattered({ square }, verts, law);
    const Problem smooth = ReadProblem(pd, Options(false)), linear = ReadProblem(pd, Options(true));
    double worstSmooth = 0.0, worstLinear = 0.0;
    for (size_t k = 0; k + 3 < verts.size(); ++k)
    {
      const Metric want = law(verts[k]) * (linear.Scale * linear.Scale);
      worstLinear =
        std::max(worstLinear, RelativeError(linear.Field->At(linear.ToInternal(verts[k])), want));
      worstSmooth =
        std::max(worstSmooth, RelativeError(smooth.Field->At(smooth.ToInternal(verts[k])), want));
    }
    AQM_CHECK(worstLinear < 1e-9, "interpolated: the data exact, worst " << worstLinear);
    AQM_CHECK(worstSmooth > 1e-3, "smoothed on the grid: not exact (the premise), " << worstSmooth);
  }

  // A wall-resolved layer given at scattered points: a cylinder of radius 0.5 in a square of side
  // 3, sizes 2e-4 + 0.1 d across and 0.05 + 0.02 d along (aspect 250 at the wall), at the points
  // of a polar grid. Interpolated, the size across the wall follows the data (0.002 from the wall,
  // where the law asks 4e-4, within 10%: linear in log space between the rings of data, a little
  // below the law) and the mesh is valid; on the 128 x 128 grid (cells of 0.023, a hundred first
  // rows high) the layer is blurred (there 6.2e-4).
  {
    auto law = [](Vec2 p)
    {
      const double r = Norm(p), d = std::max(0.0, r - 0.5);
      const double along = 0.05 + 0.02 * d, across = std::min(2e-4 + 0.1 * d, along);
      return FromDirectionSizeAspect((1.0 / r) * p, across, along / across);
    };
    std::vector<Vec2> verts;
    for (double r = 0.5 + 1e-4; r < 1.45; r += std::min(1e-4 + 0.05 * (r - 0.5), 0.05))
    {
      const int n = static_cast<int>(2 * M_PI * r / 0.02);
      for (int k = 0; k < n; ++k)
      {
        verts.push_back(
          { r * std::cos(2 * M_PI * (k + 0.5) / n), r * std::sin(2 * M_PI * (k + 0.5) / n) });
      }
    }
    const std::vector<Vec2> box{ { -1.5, -1.5 }, { 1.5, -1.5 }, { 1.5, 1.5 }, { -1.5, 1.5 } };
    std::vector<Vec2> hole = Circle(0.5, 160);
    std::reverse(hole.begin(), hole.end());
    auto pd = Scattered({ box, hole }, verts, law);
    double across[2];
    for (int interpolate = 0; interpolate < 2; ++interpolate)
    {
      const Problem pb = ReadProblem(pd, Options(interpolate == 1));
      across[interpolate] = pb.Scale * Decompose(pb.Field->At(pb.ToInternal({ 0.0, 0.502 }))).h2;
    }
    AQM_CHECK(std::fabs(across[1] / 4e-4 - 1.0) < 0.1 && across[0] > 1.3 * 4e-4,
      "size across the wall 0.002 from it (asked 4e-4): interpolated " << across[1] << ", smoothed "
                                                                       << across[0]);
    const Problem pb = ReadProblem(pd, Options(true));
    const QuadMesh mesh = MeshQuads(*pb.Dom, *pb.Field, QuadMesherSettings());
    const MeshValidity v = CheckMesh(mesh.Mesh, pb.Dom.get(), 30.0);
    AQM_CHECK(v.Valid(), "the layer interpolated: " << v.Describe());
    std::cout << "scattered layer, interpolated: " << mesh.Mesh.Quads.size() << " quads\n";
  }
  return aqmtest::Finish("TestScatteredMetric");
}
