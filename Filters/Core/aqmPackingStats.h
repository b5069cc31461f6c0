// Figures of a packing against its metric, at packing size (M/4); used by the tests, the --stats
// output of the command line and the filters' field data.
#ifndef aqmPackingStats_h
#define aqmPackingStats_h

#include "aqmRectanglePacker.h"

#include <string>

namespace aqm
{
struct PackingStatistics
{
  int Nodes = 0, Corners = 0, BoundaryNodes = 0, InteriorNodes = 0;
  double MetricArea = 0.0;     ///< integral of sqrt(det M)/4 over the domain
  double PredictedCount = 0.0; ///< MetricArea + half the boundary's metric length
  double CountOverArea = 0.0;  ///< Nodes / MetricArea
  double CountOverPredicted = 0.0;
  /// (interior nodes + half the boundary and corner nodes) / MetricArea: the share of the domain's
  /// metric area the packed cells cover, boundary cells lying half outside.
  double CoveredOverArea = 0.0;
  /// Interior nodes: metric distance (M/4 at the pair's midpoint, as the mesh quality measures
  /// edges) to the nearest node.
  double NearestMedian = 0.0, NearestP05 = 0.0, NearestP95 = 0.0;
  /// Interior nodes: angle (degrees, in metric space) of the directions to the four nearest nodes
  /// to the nearer principal axis (nodes where the metric is isotropic, Frame::Isotropic, left out:
  /// no axes).
  double AlignmentMedian = 0.0, AlignmentP90 = 0.0;
  /// Consecutive boundary nodes: metric distance (metric at the chord's midpoint).
  double BoundarySpacingMedian = 0.0, BoundarySpacingP05 = 0.0, BoundarySpacingP95 = 0.0;
  /// Validity counts (all zero for a valid packing).
  int InteriorOutside = 0;     ///< interior nodes not inside the domain
  int BoundaryOffPolyline = 0; ///< boundary nodes farther than 1e-9 (relative) from their loop
  int MissingCorners = 0;      ///< corner vertices of the input without a node
  int Iterations = 0;
  /// The initial configuration's phase lattice (aqmInteriorPacking.h): its grid nodes (0: not
  /// used) and "used" or why not.
  int PhaseGridNodes = 0;
  std::string PhaseLattice;
};

PackingStatistics ComputePackingStatistics(const Domain& domain, const MetricField& field,
  const RectanglePacking& packing, double featureAngle);

/// One JSON object, keys as the member names.
std::string ToJson(const PackingStatistics& s);
}

#endif
