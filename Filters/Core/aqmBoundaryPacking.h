// Steps 1 and 2 of the method: cells on the domain's corners, then packed along its boundary edges.
//
// A 1D packing of cells along a curve has a closed-form equilibrium: the cells are equally spaced
// in metric arc length. So, instead of simulating the 1D dynamics, every chain of boundary between
// two consecutive corners (or a whole loop without corners) gets n = round(L) cells, L its metric
// length, placed at metric arc lengths k L / n. Nodes lie exactly on the input polyline.
//
// The length is the one the interior's forces measure (aqmInteriorPacking.h): the L^4 norm of the
// unit coordinates (SpacingLength, aqmMetric.h), not their Euclidean one. Where the boundary runs
// at an angle to the metric's axes, the lattice meets it once per column (or per row, whichever
// crosses it more often): cells a unit apart in L^4 are 2^(1/4) = 1.19 apart in the metric at 45
// degrees, near one per column, while a unit apart in the metric they are 1.19 times as many as
// the columns there, and the surplus ended as triangles left over at the wall (each an irregular
// vertex of the all-quad mesh and three edges off the axes). Along the axes both are the same,
// and where the metric is isotropic (no axes; the cross field, aqmCrossField.h, gives them later,
// along the walls) the metric length is used.
// Measured over seeds 1 to 8 (aqmesh; Euclidean -> L^4, with the limit along curved walls on the
// same spacing, aqmCurvatureLimit.h; fig10/fig11/rect30/holes/shock_band): irregular vertices
// 5.40/6.65/6.15/8.12/5.82% -> 4.87/6.61/4.95/6.69/5.79%, alignment median
// 1.35/0.98/1.09/2.34/1.80 -> 1.13/1.03/0.94/2.21/1.77 degrees, 90th percentile
// 26.9/20.1/30.0/27.7/32.0 -> 25.1/19.8/30.0/27.0/30.3, the band within 0.007, the lowest metric
// scaled Jacobian 0.46/0.50/0.52/0.51/0.51 -> 0.40/0.43/0.51/0.50/0.52 (the airfoil's 0.41 ->
// 0.46). The L^3 and L^6 norms and the L^inf norm (one cell per column: 1.41 apart at 45
// degrees, beyond the packing's boundary spacing bound of 1.2) measured the same within the
// seeds' spread.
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

/// Length of the boundary of the domain, as the cells are spaced (for the node-count prediction).
double BoundaryMetricLength(const Domain& domain, const std::function<Metric(Vec2)>& packingMetric);
}

#endif
