// The repair of the alignment's count (aqm::RepairAlignmentCount).
//
// On a 3 x 3 grid of cells that the metric wants 1 by 0.5, an interior node pushed across brings
// its edges 14 or 11 degrees off. The repair brings them within 10, no edge goes further off than
// it was (or than 10 degrees), the boundary nodes stay and every quad stays strictly convex.
// Pushed so far that its edges are 31 degrees off, no step of the search brings one within 10
// degrees, and it is left alone.
//
// On the thin band's mesh before the repair (the mesher with the repair and the rotations off),
// edge by edge: an edge no further off than the 90th percentile at the start (T) goes no further
// off than it was or than 10 degrees; one further off than T may go further off, and some do (the
// edges beyond T do not count in the percentile, and letting them go further off is what brings
// more edges within 10 degrees); edges within 3 degrees stay so, the band keeps its edges, the
// boundary nodes stay and the mesh stays valid. The 90th percentile falls (23.6 to 9.9 degrees,
// seed 1, with the global solve's Cauchy scale 0.1, 652 -> 674 edges within 10 degrees, 9 of the
// 75 edges beyond T further off; 23.4 to 9.6 with 0.08; 26.3 to 10.8 before the edge-length repair
// kept edges within 10 degrees so; to 21.4 with the repair's first form, which let no edge go
// further off).
#include "Core/aqmMeshCheck.h"
#include "Core/aqmMeshQuality.h"
#include "Core/aqmQuadMesher.h"
#include "Core/aqmQuadSmoothing.h"
#include "aqmBundledCases.h"
#include "aqmMeshTest.h"
#include "aqmTest.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace aqm;
using aqmtest::StrictlyConvex;

namespace
{
/// Sizes 1 along x and 0.5 along y.
const Metric Stretched{ 1.0, 0.0, 4.0 };

/// The 4 x 4 nodes (i, 0.5 j), node (1, 0.5) moved up by `dy`.
MixedMesh Grid(double dy)
{
  MixedMesh m;
  for (int j = 0; j <= 3; ++j)
  {
    for (int i = 0; i <= 3; ++i)
    {
      m.Points.push_back({ double(i), 0.5 * j });
    }
  }
  m.Points[4 + 1].y += dy;
  for (int j = 0; j < 3; ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      const int a = 4 * j + i;
      m.Quads.push_back({ { a, a + 1, a + 5, a + 4 } });
    }
  }
  return m;
}

/// Every edge's angle to the metric's axes, in the order of the quads' sides.
std::vector<double> Angles(const MixedMesh& m)
{
  const Frame f = Decompose(Stretched);
  std::vector<double> out;
  for (const auto& q : m.Quads)
  {
    for (int k = 0; k < 4; ++k)
    {
      out.push_back(AngleToAxes(m.Points[q[(k + 1) % 4]] - m.Points[q[k]], f));
    }
  }
  return out;
}

/// Every quad side as (smaller, larger) node, sorted: an interior edge twice, a boundary edge once.
std::vector<std::pair<int, int>> Sides(const MixedMesh& m)
{
  std::vector<std::pair<int, int>> out;
  for (const auto& q : m.Quads)
  {
    for (int k = 0; k < 4; ++k)
    {
      out.emplace_back(std::min(q[k], q[(k + 1) % 4]), std::max(q[k], q[(k + 1) % 4]));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Each edge of the mesh once.
std::vector<std::pair<int, int>> Edges(const MixedMesh& m)
{
  std::vector<std::pair<int, int>> out = Sides(m);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// An edge's angle to the axes and metric length, as aqmMeshQuality takes them: with the
/// log-Euclidean mean of its ends' tensors (angle -1 where that has no axes).
std::pair<double, double> EdgeAt(const MixedMesh& m, const MetricField& field, int a, int b)
{
  const Metric mean = Exp((Log(field.At(m.Points[a])) + Log(field.At(m.Points[b]))) * 0.5);
  const Vec2 d = m.Points[b] - m.Points[a];
  const Frame f = Decompose(mean);
  return { f.Isotropic() ? -1.0 : AngleToAxes(d, f), mean.Length(d) };
}

void ThinBand(const char* dir)
{
  const Problem pb = aqmcases::Read(dir, "shock_band.vtp", 2);
  QuadMesherSettings settings;
  settings.RepairAlignment = settings.RotatePoorQuads = false;
  const MixedMesh before = MeshQuads(*pb.Dom, *pb.Field, settings).Mesh;
  MixedMesh after = before;
  const auto metric = [&pb](Vec2 p) { return pb.Field->At(p); };
  AQM_CHECK(RepairAlignmentCount(after, metric) > 0, "thin band: nodes moved");
  const MeshQuality qb = ComputeMeshQuality(before, *pb.Field);
  const MeshQuality qa = ComputeMeshQuality(after, *pb.Field);
  const double t = std::max(10.0, qb.AlignmentP90);
  std::cout << "thin band: alignment " << qb.AlignmentMedian << " / " << qb.AlignmentP90
            << " before, " << qa.AlignmentMedian << " / " << qa.AlignmentP90 << " after\n";
  AQM_CHECK(qa.AlignmentP90 < qb.AlignmentP90 - 2.0, "thin band: the 90th percentile falls");
  AQM_CHECK(qa.AlignmentMedian <= qb.AlignmentMedian + 0.3, "thin band: the median stays");
  int beyond = 0, further = 0, within = 0, withinBefore = 0;
  for (const auto& [a, b] : Edges(before))
  {
    const auto [was, wasLength] = EdgeAt(before, *pb.Field, a, b);
    const auto [now, nowLength] = EdgeAt(after, *pb.Field, a, b);
    const bool wasInBand = wasLength >= M_SQRT1_2 && wasLength <= M_SQRT2;
    AQM_CHECK(!wasInBand || (nowLength >= M_SQRT1_2 && nowLength <= M_SQRT2),
      "thin band: edge " << a << "-" << b << " left the band");
    if (was < 0.0)
    {
      continue;
    }
    AQM_CHECK(now >= 0.0, "thin band: edge " << a << "-" << b << " turned isotropic");
    AQM_CHECK(was > 3.0 || now <= 3.0 + 1e-9, "thin band: edge " << a << "-" << b << " left 3");
    AQM_CHECK(was > t || now <= std::max(was, 10.0) + 1e-9,
      "thin band: edge " << a << "-" << b << " " << was << " -> " << now << " degrees");
    beyond += was > t;
    further += was > t && now > was + 1e-9;
    withinBefore += was <= 10.0;
    within += now <= 10.0;
  }
  std::cout << "thin band: " << beyond << " edges beyond " << t << " degrees, " << further
            << " of them further off; " << withinBefore << " -> " << within
            << " edges within 10 degrees\n";
  AQM_CHECK(further > 0, "thin band: some edge beyond the percentile goes further off");
  AQM_CHECK(within > withinBefore, "thin band: more edges within 10 degrees");
  const MeshValidity v = CheckMesh(after, pb.Dom.get(), 30.0);
  AQM_CHECK(v.Valid(), "thin band: " << v.Describe());
  // Boundary nodes: the ends of the edges in one quad only.
  const std::vector<char> onBoundary = aqmtest::BoundaryNodes(before);
  int boundary = 0;
  for (size_t n = 0; n < onBoundary.size(); ++n)
  {
    if (onBoundary[n])
    {
      ++boundary;
      AQM_CHECK(after.Points[n].x == before.Points[n].x && after.Points[n].y == before.Points[n].y,
        "thin band: boundary node " << n << " stays");
    }
  }
  AQM_CHECK(boundary > 0, "thin band: boundary nodes found");
}
}

int main(int argc, char* argv[])
{
  const auto metric = [](Vec2) { return Stretched; };
  const std::vector<int> boundary = { 0, 1, 2, 3, 4, 7, 8, 11, 12, 13, 14, 15 };
  // Pushed by 0.25 (14 degrees) and by 0.194 (11 degrees, just past the tolerance).
  for (const double dy : { 0.25, 0.194 })
  {
    MixedMesh m = Grid(dy);
    const MixedMesh before = m;
    const std::vector<double> was = Angles(m);
    int off = 0;
    for (double a : was)
    {
      off += a > 10.0 ? 1 : 0;
    }
    AQM_CHECK(off == 4, "pushed node: its two edges (in two quads each) off, " << off);
    AQM_CHECK(RepairAlignmentCount(m, metric) > 0, "pushed node: moved");
    const std::vector<double> now = Angles(m);
    for (size_t k = 0; k < now.size(); ++k)
    {
      AQM_CHECK(
        now[k] <= 10.0 + 1e-9, "pushed node: side " << k << " " << now[k] << " degrees off");
      AQM_CHECK(
        now[k] <= std::max(was[k], 10.0) + 1e-9, "pushed node: side " << k << " further off");
      AQM_CHECK(
        was[k] > 3.0 || now[k] <= 3.0 + 1e-9, "pushed node: side " << k << " left 3 degrees");
    }
    AQM_CHECK(StrictlyConvex(m), "pushed node: every quad strictly convex");
    for (int v : boundary)
    {
      AQM_CHECK(m.Points[v].x == before.Points[v].x && m.Points[v].y == before.Points[v].y,
        "pushed node: boundary node " << v << " stays");
    }
  }
  {
    MixedMesh m = Grid(0.6);
    const MixedMesh before = m;
    AQM_CHECK(RepairAlignmentCount(m, metric) == 0, "far node: 31 degrees off, left alone");
    for (size_t v = 0; v < m.Points.size(); ++v)
    {
      AQM_CHECK(m.Points[v].x == before.Points[v].x && m.Points[v].y == before.Points[v].y,
        "far node: node " << v << " stays");
    }
  }
  if (argc < 2)
  {
    std::cerr << "usage: TestAlignmentRepair DATA_DIR\n";
    return 2;
  }
  ThinBand(argv[1]);
  return aqmtest::Finish("TestAlignmentRepair");
}
