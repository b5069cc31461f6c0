// The edge rotations at poor quads (aqm::RotatePoorQuadEdges) on small all-quad meshes: two quads
// cut along the wrong diagonal of their hexagon are cut along the right one; quads above the
// floor, measured in metric space, are left alone even when poor in physical space. Area,
// orientation, convexity and the boundary nodes stay.
#include "Core/aqmPredicates.h"
#include "Core/aqmQuadSmoothing.h"
#include "aqmMeshTest.h"
#include "aqmTest.h"

#include <algorithm>
#include <cmath>
#include <set>

using namespace aqm;
using aqmtest::Area;
using aqmtest::StrictlyConvex;

namespace
{
double WorstQuality(const MixedMesh& m, const Metric& metric)
{
  double w = 1.0;
  for (const auto& q : m.Quads)
  {
    w = std::min(w,
      MetricScaledJacobian(
        { m.Points[q[0]], m.Points[q[1]], m.Points[q[2]], m.Points[q[3]] }, metric));
  }
  return w;
}

/// Two quads of a 2 x 1 strip whose middle nodes are pushed out by `bulge` (times `sy` in y),
/// cut along the diagonal 0-3 instead of between the middle nodes 1 and 4.
MixedMesh Strip(double bulge, double sy)
{
  MixedMesh m;
  m.Points = { { 0, 0 }, { 1, -bulge * sy }, { 2, 0 }, { 2, sy }, { 1, (1 + bulge) * sy },
    { 0, sy } };
  m.Quads = { { { 0, 1, 2, 3 } }, { { 3, 4, 5, 0 } } };
  return m;
}

/// Rotates with a constant metric and checks what must hold whether or not it rotates.
int RotateAndCheck(MixedMesh& m, const Metric& metric, const char* name)
{
  const MixedMesh before = m;
  const int n = RotatePoorQuadEdges(m, [&](Vec2) { return metric; });
  AQM_CHECK(m.Quads.size() == before.Quads.size(), name << ": as many quads");
  AQM_CHECK(std::fabs(Area(m) - Area(before)) < 1e-12, name << ": the same area");
  AQM_CHECK(StrictlyConvex(m), name << ": every quad strictly convex, counter-clockwise");
  AQM_CHECK(WorstQuality(m, metric) >= WorstQuality(before, metric), name << ": no worse");
  // Every node is on the boundary in the strips below.
  for (size_t v = 0; v < m.Points.size(); ++v)
  {
    AQM_CHECK(m.Points[v].x == before.Points[v].x && m.Points[v].y == before.Points[v].y,
      name << ": boundary node " << v << " stays");
  }
  return n;
}
}

int main()
{
  const Metric isotropic{ 1.0, 0.0, 1.0 };
  // The strip with its middle nodes 0.14 out: cut along 0-3, the corner at node 1 is 164.1
  // degrees (sine 0.274, below the floor of 0.3); between the middle nodes, both quads are near
  // squares.
  {
    MixedMesh m = Strip(0.14, 1.0);
    AQM_CHECK(WorstQuality(m, isotropic) < 0.28, "strip: poor before");
    AQM_CHECK(RotateAndCheck(m, isotropic, "strip") == 1, "strip: one rotation");
    for (const auto& q : m.Quads)
    {
      const std::set<int> v(q.begin(), q.end());
      AQM_CHECK(v.count(1) && v.count(4), "strip: both quads along the cut 1-4");
    }
    AQM_CHECK(WorstQuality(m, isotropic) > 0.9, "strip: near squares after");
  }
  // Pushed out by 0.2, the corner is 157.4 degrees (sine 0.385): above the floor, left alone
  // though the rotation would raise it to 0.96.
  {
    MixedMesh m = Strip(0.2, 1.0);
    AQM_CHECK(RotateAndCheck(m, isotropic, "fair strip") == 0, "fair strip: no rotation");
  }
  // Pulled in by 0.1, the quad (0, 1, 2, 3) is not convex at node 1; cut between the middle
  // nodes both would be. Left alone: such a mesh is invalid, and the quad mesher makes it again.
  {
    MixedMesh m = Strip(-0.1, 1.0);
    AQM_CHECK(WorstQuality(m, isotropic) < 0.0, "folded strip: not convex before");
    const MixedMesh before = m;
    AQM_CHECK(
      RotatePoorQuadEdges(m, [&](Vec2) { return isotropic; }) == 0 && m.Quads == before.Quads,
      "folded strip: no rotation");
  }
  // The fair strip squashed ten times in y, with a metric ten times finer in y: in physical space
  // the corner is 177.7 degrees (sine 0.04), in metric space the fair strip's. Measured in the
  // metric, left alone; the poor strip squashed so is rotated.
  {
    const Metric fine{ 1.0, 0.0, 100.0 };
    MixedMesh m = Strip(0.2, 0.1);
    AQM_CHECK(RotateAndCheck(m, fine, "squashed fair strip") == 0,
      "squashed fair strip: no rotation (the metric's measure)");
    MixedMesh p = Strip(0.14, 0.1);
    AQM_CHECK(
      RotateAndCheck(p, fine, "squashed poor strip") == 1, "squashed poor strip: one rotation");
  }
  // A 4 x 2 grid of unit cells whose bottom middle pair is cut along (1, 0)-(3, 1), the node
  // (2, 0) pushed 0.14 down and the interior node (2, 1) 0.14 up: a rotation gives the grid back,
  // every interior node in four quads, and no quad below 0.9; the boundary nodes stay.
  {
    MixedMesh m;
    for (int y = 0; y <= 2; ++y)
    {
      for (int x = 0; x <= 4; ++x)
      {
        m.Points.push_back({ double(x), double(y) });
      }
    }
    auto id = [](int x, int y) { return 5 * y + x; };
    m.Points[id(2, 0)].y = -0.14;
    m.Points[id(2, 1)].y = 1.14;
    for (int y = 0; y < 2; ++y)
    {
      for (int x = 0; x < 4; ++x)
      {
        if (y == 0 && (x == 1 || x == 2))
        {
          continue;
        }
        m.Quads.push_back({ { id(x, y), id(x + 1, y), id(x + 1, y + 1), id(x, y + 1) } });
      }
    }
    m.Quads.push_back({ { id(1, 0), id(2, 0), id(3, 0), id(3, 1) } });
    m.Quads.push_back({ { id(3, 1), id(2, 1), id(1, 1), id(1, 0) } });
    const MixedMesh before = m;
    AQM_CHECK(WorstQuality(m, isotropic) < 0.28, "grid: poor before");
    AQM_CHECK(RotatePoorQuadEdges(m, [&](Vec2) { return isotropic; }) == 1, "grid: one rotation");
    AQM_CHECK(StrictlyConvex(m) && std::fabs(Area(m) - Area(before)) < 1e-12 &&
        WorstQuality(m, isotropic) > 0.9,
      "grid: convex, the same area, no quad below 0.9");
    for (const int v : { id(1, 1), id(2, 1), id(3, 1) })
    {
      int quads = 0;
      for (const auto& q : m.Quads)
      {
        quads += static_cast<int>(std::count(q.begin(), q.end(), v));
      }
      AQM_CHECK(quads == 4, "grid: interior node " << v << " in " << quads << " quads, 4 asked");
    }
    for (size_t v = 0; v < m.Points.size(); ++v)
    {
      const bool interior = v == size_t(id(1, 1)) || v == size_t(id(2, 1)) || v == size_t(id(3, 1));
      AQM_CHECK(
        interior || (m.Points[v].x == before.Points[v].x && m.Points[v].y == before.Points[v].y),
        "grid: boundary node " << v << " stays");
    }
  }
  return aqmtest::Finish("TestPoorQuadRotation");
}
