// The repair of the alignment's count (aqm::RepairAlignmentCount) on a 3 x 3 grid of cells that
// the metric wants 1 by 0.5: an interior node pushed across brings its edges 14 or 11 degrees off;
// the repair brings them within 10, and no edge goes further off than it was (or than 10 degrees),
// the boundary nodes stay and every quad stays strictly convex. Pushed so far that its edges are
// 31 degrees off, past the 25 the repair looks at, it is left alone.
#include "Core/aqmMeshQuality.h"
#include "Core/aqmQuadSmoothing.h"
#include "aqmMeshTest.h"
#include "aqmTest.h"

#include <cmath>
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
}

int main()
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
  return aqmtest::Finish("TestAlignmentRepair");
}
