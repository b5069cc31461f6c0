// Quality of a 2D mesh against a metric given at its points, measured the same way for any mesher
// (issue 3's definitions):
//  - metric edge length sqrt(e^T M e), M at the edge midpoint, and the share of edges in the band
//    [1/sqrt(2), sqrt(2)] that MMG and BAMG use;
//  - scaled Jacobian of each quad (minimum over its corners of the sine of the corner angle,
//  negative
//    when not convex) after mapping it by M^(1/2) at its centroid, and the same in physical space;
//  - alignment: for each edge, the angle to the nearer principal axis of M at its midpoint; where
//    M is isotropic (Frame::Isotropic, sizes equal to 1e-6) it has no axes, every direction being
//    one, and the edge is left out of the alignment's median and 90th percentile (counted in
//    IsotropicEdges instead; a cell's worst alignment is over its other edges, NaN if none);
//  - element count over the metric area (the integral of sqrt(det M) over the mesh);
//  - share of interior vertices whose valence is not 4.
// M between points is the log-Euclidean mean of the points' tensors (aqmMetricField.h).
#ifndef aqmMeshQuality_h
#define aqmMeshQuality_h

#include "aqmMetric.h"
#include "aqmMetricField.h"
#include "aqmQuadConversion.h"

#include <string>
#include <vector>

namespace aqm
{
struct MeshQuality
{
  int Quads = 0, Triangles = 0, Edges = 0, InteriorVertices = 0;
  double EdgeLengthMin = 0.0, EdgeLengthMedian = 0.0, EdgeLengthMax = 0.0;
  double EdgesInBand = 0.0; ///< share of edges with metric length in [1/sqrt(2), sqrt(2)]
  double MetricJacobianMin = 0.0, MetricJacobianMean = 0.0, MetricJacobianAbove05 = 0.0;
  double PhysicalJacobianMin = 0.0, PhysicalJacobianMean = 0.0, PhysicalJacobianAbove05 = 0.0;
  double AlignmentMedian = 0.0, AlignmentP90 = 0.0; ///< degrees, over the anisotropic edges
  double IsotropicEdges = 0.0; ///< share of edges where M is isotropic (no alignment measured)
  /// Shares of the anisotropic edges (those the percentiles are over) more than 10 degrees off the
  /// axes: all of them, and those on the boundary, which follow the input boundary wherever the
  /// nodes are on it. The 90th percentile is within 10 degrees when the first is at most 0.1; the
  /// second is the part of that budget the boundary's direction takes.
  double EdgesOff10Degrees = 0.0, BoundaryEdgesOff10Degrees = 0.0;
  double MetricArea = 0.0; ///< integral of sqrt(det M) over the elements
  double ElementsOverMetricArea = 0.0;
  double IrregularVertices = 0.0; ///< share of interior vertices of valence other than 4

  /// Per element (quads first, then triangles): metric and physical scaled Jacobian (triangles: the
  /// corners' sines scaled so that an equilateral triangle has 1), worst metric edge-length ratio
  /// max(l, 1/l), worst edge alignment.
  std::vector<double> CellMetricJacobian, CellPhysicalJacobian, CellEdgeRatio, CellAlignment;
  std::string ToJson() const;
};

/// `metrics`: one tensor per mesh point (final size).
MeshQuality ComputeMeshQuality(const MixedMesh& mesh, const std::vector<Metric>& metrics);
/// The same with the field's tensor at every mesh point.
MeshQuality ComputeMeshQuality(const MixedMesh& mesh, const MetricField& field);

/// A cell's metric sine, the measure's per-cell step: the smallest corner sine of the cell
/// x[0..n) (n = 3 or 4) mapped by M^(1/2) about its centroid, M = exp(meanLog) (meanLog the mean of
/// the corners' log-tensors), which is returned in m.
double CellMetricSine(const Vec2* x, int n, const Metric& meanLog, Metric& m);

/// The alignment's per-edge step: the angle of d to the nearer of f's axes, in degrees (0 to 45).
double AngleToAxes(Vec2 d, const Frame& f);
/// The log-Euclidean mean of tensors.
Metric LogMean(const Metric* const* tensors, int n);
}

#endif
