// Steps 1 and 2 of the method: cells on the domain's corners, then packed along its boundary edges.
//
// A 1D packing of cells along a curve has a closed-form equilibrium: the cells are equally spaced
// in metric arc length. So, instead of simulating the 1D dynamics, every chain of boundary between
// two consecutive corners (or a whole loop without corners) gets n = round(L) cells, L its metric
// length, placed at metric arc lengths k L / n. Nodes lie exactly on the input polyline.
#ifndef aqmBoundaryPacking_h
#define aqmBoundaryPacking_h

#include "aqmDomain.h"
#include "aqmMetric.h"

#include <functional>
#include <vector>

namespace aqm
{
struct BoundaryNode
{
  Vec2 X;
  int Loop = 0;
  int Segment = 0; ///< the node lies on segment [Segment, Segment + 1] of its loop
  double T = 0.0;  ///< at parameter T in [0, 1) along that segment
  bool Corner = false;
};

struct BoundaryPacking
{
  std::vector<BoundaryNode> Nodes;
  /// For each loop, its nodes in loop order.
  std::vector<std::vector<int>> LoopNodes;
};

/// `packingMetric` is the metric at packing size (M/4); `featureAngleDeg` decides corners;
/// `maxTurnDeg` is the largest turning of the boundary over one cell (180: no curvature rule).
BoundaryPacking PackBoundary(const Domain& domain, const std::function<Metric(Vec2)>& packingMetric,
  double featureAngleDeg, double maxTurnDeg = 180.0);

/// Metric length of the boundary of the domain (for the node-count prediction).
double BoundaryMetricLength(const Domain& domain, const std::function<Metric(Vec2)>& packingMetric);
}

#endif
