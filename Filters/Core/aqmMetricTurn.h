// How fast the metric's directions turn against the length of its cells (beyond the paper): a
// diagnostic of the user's metric, measured before meshing.
//
// A rectangle of the packing is straight over its long side h1. Where the metric's long side turns
// by an angle t over that length, a row of such cells must bend by t at every cell (the direction
// turning along the row) or their rows must end (it turning across them, so that neighbouring rows
// converge or diverge), and no lattice of rectangles follows it. The number that matters is
//   turn = h1 |grad theta|   (radians; theta the angle of the long side),
// measured here as the change of the long side's angle across one cell's length, between
// p - h1/2 u and p + h1/2 u for u = x and y (the two combined as the length of the vector they
// make), which is h1 |grad theta| where theta is linear over the cell and bounded by pi/2 per
// component where the field turns abruptly.
//
// Measured on the metric as the user gives it (before the limit along curved walls, which turns
// the axes near a wall oblique to them, and before the cross field, which only orients isotropic
// tensors), sampled on a regular grid over the domain (Resolution cells along the longer side of
// its bounding box) at the cells' centres inside it where the aspect ratio is at least MinAspect
// (near 1 the axes hardly matter and, at 1, are an artefact); a difference with an end whose
// aspect ratio is below EndAspect counts as 0. A layer thinner than the grid's cells is seen by
// few samples (the airfoil's: 65 of 7,739). The ends of a difference can lie outside the domain
// (in a hole, across a slit), where the field extends its nearest data: a turn measured there
// is the extension's.
//
// What it tells, on the 300 random inputs of Testing/Cxx/TestRandomInputs.cxx (docs/mesh.md,
// "Random inputs"; a mesh counted poor with less than 0.85 of its edges in the metric band or a
// metric scaled Jacobian below 0.15): 87 meshes were poor. The turn exceeds PoorTurn = 0.2 on at
// least half of the sampled area (WarnShare; the median turn is above 0.2) on 82 inputs, 61 of them
// poor, against 26 poor among the other 218 (16 of them small meshes, under 400 quads, 9 others
// at aspect ratios of 20 or 40). The filters warn then. A warning on the 90th percentile above
// 0.3 would flag 96 (64 poor), one on the largest turn above 0.5 76 (58 poor); both would warn on
// fig11's domain (90th percentile 0.41, largest 2.2 at a corner, where its directions, the
// boundary's normals smoothed, turn by 90 degrees; its mesh has 0.975 of its edges in the band),
// which is not poor. No bundled case warns but
// Data/oblique_star_aspect40.vtp (0.79 of its area above 0.2; band 0.726, metric scaled Jacobian
// min 0.08); fig11 has 0.23, the airfoil 0.17, the others 0.
#ifndef aqmMetricTurn_h
#define aqmMetricTurn_h

#include "aqmDomain.h"
#include "aqmMetricField.h"

namespace aqm
{
struct MetricTurnOptions
{
  int Resolution = 100;
  double MinAspect = 2.0;
  double EndAspect = 1.25;
  /// The turn above which quality falls (the random inputs' table in docs/mesh.md).
  double PoorTurn = 0.2;
  /// The share of the sampled area above PoorTurn from which the report's Warn is set.
  double WarnShare = 0.5;
};

struct MetricTurnReport
{
  int Samples = 0;         ///< grid cell centres inside the domain, aspect >= MinAspect
  int DomainSamples = 0;   ///< grid cell centres inside the domain
  double Median = 0.0;     ///< of the turn over the Samples
  double P90 = 0.0;        ///< its 90th percentile
  double Max = 0.0;        ///< its largest value
  Vec2 MaxAt{ 0.0, 0.0 };  ///< where that is (field coordinates; 0, 0 without samples)
  double ShareAbove = 0.0; ///< share of the Samples with a turn above PoorTurn
  double PoorTurn = 0.0;   ///< the options' PoorTurn
  double WarnShare = 0.0;  ///< the options' WarnShare
  bool Warn = false;       ///< ShareAbove >= WarnShare (and some samples)
};

/// The turn of the field's long side over one cell's length, sampled over the domain.
MetricTurnReport MeasureMetricTurn(
  const Domain& domain, const MetricField& field, const MetricTurnOptions& options = {});
}

#endif
