// Steps 1 to 4 of the method in one call: corners, boundary edges, faces, nodes at the cell
// centres.
//
// The metric field gives M at final size (aqmMetric.h); packing uses M/4, cells twice the final
// size, because the conversion to quads splits every element once (paper section 4.5).
#ifndef aqmRectanglePacker_h
#define aqmRectanglePacker_h

#include "aqmBoundaryPacking.h"
#include "aqmDomain.h"
#include "aqmInteriorPacking.h"
#include "aqmMetricField.h"

namespace aqm
{
struct RectanglePackerSettings
{
  double FeatureAngle = 30.0;  ///< degrees; sharper boundary vertices are corners
  double MaximumNodes = 5.0e6; ///< predicted node counts above this are refused before packing
  /// Largest turning of the boundary over one boundary cell, degrees (more cells where it turns
  /// faster, so that the final mesh can put its boundary midpoints on the curve); 180 turns it off.
  double MaximumBoundaryTurn = 50.0;
  PackingOptions Packing;
};

struct RectanglePacking
{
  BoundaryPacking Boundary;    ///< the fixed nodes; their indices are the first in Nodes
  PackedNodes Nodes;           ///< every node: boundary ones first, then interior ones
  double PredictedCount = 0.0; ///< metric area + half the metric perimeter, at packing size
};

/// The packing metric M/4 of a field.
std::function<Metric(Vec2)> PackingMetric(const MetricField& field);

/// Predicted node count: integral of sqrt(det M)/4 plus half the boundary's metric length (a
/// lattice of unit spacing whose boundary nodes lie on the boundary has that many nodes).
double PredictNodeCount(const Domain& domain, const std::function<Metric(Vec2)>& packingMetric);

/// Throws InputError when a predicted node count exceeds the limit, naming both.
void CheckNodeCount(double predicted, double maximum);

/// Throws InputError when the prediction exceeds settings.MaximumNodes, Aborted on abort.
RectanglePacking PackRectangles(
  const Domain& domain, const MetricField& field, const RectanglePackerSettings& settings);
}

#endif
