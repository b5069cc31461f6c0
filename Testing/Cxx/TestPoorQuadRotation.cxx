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
  // The strip with its middle nodes 0.1 out: cut along 0-3, the corner at node 1 is 168.6
  // degrees (sine 0.20, below the floor of 0.3); between the middle nodes, both quads are near
  // squares.
  {
    MixedMesh m = Strip(0.1, 1.0);
    AQM_CHECK(WorstQuality(m, isotropic) < 0.3, "strip: poor before");
    AQM_CHECK(RotateAndCheck(m, isotropic, "strip") == 1, "strip: one rotation");
    for (const auto& q : m.Quads)
    {
      const std::set<int> v(q.begin(), q.end());
      AQM_CHECK(v.count(1) && v.count(4), "strip: both quads along the cut 1-4");
    }
    AQM_CHECK(WorstQuality(m, isotropic) > 0.9, "strip: near squares after");
  }
  // Pushed out by 0.3, the corner is 146.6 degrees (sine 0.55): above the floor, left alone.
  {
    MixedMesh m = Strip(0.3, 1.0);
    AQM_CHECK(RotateAndCheck(m, isotropic, "fair strip") == 0, "fair strip: no rotation");
  }
  // The fair strip squashed ten times in y, with a metric ten times finer in y: in physical space
  // the corner is 176.6 degrees (sine 0.06), in metric space the fair strip's. Measured in the
  // metric, left alone; the unsquashed poor strip squashed so is rotated.
  {
    const Metric fine{ 1.0, 0.0, 100.0 };
    MixedMesh m = Strip(0.3, 0.1);
    AQM_CHECK(RotateAndCheck(m, fine, "squashed fair strip") == 0,
      "squashed fair strip: no rotation (the metric's measure)");
    MixedMesh p = Strip(0.1, 0.1);
    AQM_CHECK(
      RotateAndCheck(p, fine, "squashed poor strip") == 1, "squashed poor strip: one rotation");
  }
  return aqmtest::Finish("TestPoorQuadRotation");
}
