// The metric from a solution's Hessian: the step before meshing in an adaptation loop (solve on a
// coarse mesh, build the metric from the solution, mesh again).
//
// 1. Recovery. At every point, the gradient and the Hessian of the sampled field u are the least-
//    squares fit of the quadratic u_i + g.d + d^T H d / 2 to the values at its neighbours (the
//    points sharing a triangle or a quad with it, its loop neighbours in larger polygons, extended
//    ring by ring until at least MinFitPoints take part and they determine the fit: boundary
//    points too). Exact for quadratic fields. Points in no cell have no fit.
// 2. The metric, optimal for the linear interpolation error of u in the L^p norm (Loseille and
//    Alauzet, "Continuous mesh framework", 2011, in 2D):
//        M = D (det |H|)^(-1 / (2p + 2)) |H|,
//    |H| the Hessian with its eigenvalues made absolute; p = infinity gives M = D |H|. The constant
//    D makes the complexity, the integral of sqrt(det M) over the domain, the number of elements
//    asked: in this project's convention (the mesher's ElementsOverMetricArea), about that many
//    quads. The sizes are bounded by MinSize and MaxSize and the aspect ratio by MaxAspectRatio,
//    the gradation applied, and D sought in log D against the log of the complexity (which grows
//    with it: secant steps to a bracket, then regula falsi) so that the bounded, graded metric
//    has the complexity asked, where the bounds allow it.
// Several fields (a velocity's components, a pressure): each field's |H| relative to its own
// range, and their intersection at each point in place of |H| in step 2 (see HessianMetric).
// A field whose Hessian vanishes everywhere (a linear field, up to its values' rounding) gets the
// uniform isotropic metric of that complexity. The work is done in unit sizes (the bounding box's
// diagonal 1, the values' range 1), so that sizes of 1e-100 or 1e100 stay within double's range.
#ifndef aqmHessianMetric_h
#define aqmHessianMetric_h

#include "aqmMetric.h"

#include <functional>
#include <string>
#include <vector>

namespace aqm
{
/// A scalar field sampled at the points of a planar mesh: the cells as loops of point indices
/// (triangles, quads, polygons; counter-clockwise or not).
struct SampledField
{
  std::vector<Vec2> X;
  std::vector<double> U;
  std::vector<std::vector<int>> Cells;
  /// Further fields sampled at the same points (the components of a velocity, a pressure): the
  /// metric then refines for every field (see HessianMetric).
  std::vector<std::vector<double>> Others;
  /// Optional, per field (U, then Others): its name in messages ("vel[1]"), the array it comes
  /// from (fields of one array share their units), and its values' relative rounding (the
  /// machine epsilon of their type: double's by default, single precision's for float arrays;
  /// see HessianMetric).
  std::vector<std::string> Labels;
  std::vector<int> Array;
  std::vector<double> Resolution;
};

struct HessianMetricOptions
{
  /// The complexity asked: about the number of final quads.
  double TargetElements = 2000.0;
  /// The L^p norm of the interpolation error the metric is optimal for; 0 means infinity. p = 1
  /// refines weak features more, infinity the strongest ones only.
  double Norm = 2.0;
  /// Bounds of the final sizes h_i (0: automatic, 1e-5 and 0.25 times the bounding-box diagonal).
  double MinSize = 0.0;
  double MaxSize = 0.0;
  /// Largest aspect ratio h1 / h2.
  double MaxAspectRatio = 100.0;
  /// Size gradation (Alauzet, "Size gradation control of anisotropic meshes", 2010): along a cell
  /// edge e from point i to j, M_j is intersected with M_i / (1 + l ln(beta))^2, l the metric
  /// length of e in M_i, so that sizes grow by at most about beta per element, in every direction
  /// (0 or 1: none). The complexity is met after it. Measured on the bundled front (1,000, 2,000
  /// and 4,000 elements asked, seeds 1 and 2, means; none / 1.1 / 1.2 / 1.3 / 1.5 / 2): edges in
  /// the band 0.943 / 0.977 / 0.969 / 0.965 / 0.949 / 0.938, irregular vertices 8.2 / 6.0 / 6.7 /
  /// 7.1 / 7.4 / 8.3%, alignment median 2.36 / 1.67 / 1.95 / 2.16 / 2.31 / 2.40 degrees; but the
  /// front's interpolation error (L2, 1,000 and 4,000 asked, seed 1) 1.43e-3 and 3.52e-4 with
  /// none, 2.33e-3 and 3.60e-4 at 1.1, 1.66e-3 and 3.18e-4 at 1.2, 1.42e-3 and 3.13e-4 at 1.3,
  /// 1.40e-3 and 3.28e-4 at 1.5: a stronger gradation makes better quads and keeps fewer where
  /// the error asks for them. 1.3 (MMG's default too) keeps the error and most of the gain.
  double Gradation = 1.3;
  /// Fewest neighbours in a point's fit (at least 5, the unknowns).
  int MinFitPoints = 9;
  /// Called between the stages (on the calling thread) with the stage and the fraction done;
  /// false aborts: HessianMetric throws Aborted.
  std::function<bool(const char* stage, double fraction)> Progress;
};

struct HessianMetricReport
{
  double Complexity = 0.0; ///< the integral of sqrt(det M) reached
  double Area = 0.0;       ///< the cells' area
  double MinSize = 0.0;    ///< the bounds used
  double MaxSize = 0.0;
  int ClampedMinSize = 0; ///< points where a bound holds a size
  int ClampedMaxSize = 0;
  int ClampedAspect = 0;
  int WideFits = 0;       ///< points whose fit needed more than two rings of neighbours
  int UnusedPoints = 0;   ///< points in no cell (no fit; their metric the bounds' largest size)
  int GradedPoints = 0;   ///< points whose metric the gradation refined
  int GradationSteps = 0; ///< gradations run while D was sought
  double RecoverySeconds = 0.0; ///< the fits (and the fields' intersection)
  double MetricSeconds = 0.0;   ///< the metric and its normalisation, gradations included
  int Fields = 1;               ///< fields taken (U and Others)
  int ConstantFields = 0;       ///< fields constant to rounding (left out, see HessianMetric)
  int LinearFields = 0;         ///< other fields whose Hessian vanishes (left out)
  bool ZeroHessian = false;     ///< every field's Hessian vanishes: a uniform metric
  bool TargetReached = true;    ///< false when the bounds keep the complexity from the target
  /// false when the search for D stopped short of the target though the bounds allow it
  bool SearchConverged = true;
};

/// Per point, the recovered Hessian [[xx, xy], [xy, yy]] (not necessarily definite). Throws
/// InputError when a point's neighbours cannot determine a quadratic (all on a line), naming it.
std::vector<Metric> RecoverHessian(const SampledField& field, const HessianMetricOptions& options,
  HessianMetricReport* report = nullptr);

/// Per point, the metric (final sizes), and the recovered Hessian of U if `hessian` is given.
/// Several fields (Others): each field's |H| is taken in units of its own range (a field and the
/// same field times 1000 refine alike), the |H| of the curved ones are intersected at each point
/// (pairwise by simultaneous reduction: for two, in their common eigenbasis, the larger of the two
/// in each direction; up to four, the mean over every order of intersection, as pairwise
/// intersection is not associative; more, in the order of their determinants at each point: a
/// metric at least each field's in every direction, which the fields' order does not change),
/// and the L^p scaling, the bounds, the
/// gradation and D act on the intersection, so that the complexity is still the number asked.
/// Left out: linear fields (their Hessian vanishes), and constant ones, whose values vary by at
/// most 1,000 units of their Resolution times their magnitude or the largest magnitude among the
/// fields of their Array (noise about a constant, or about 0 in a velocity's z component: ranged
/// to 1, noise has a Hessian as large as any field's). Throws
/// InputError on bad input (sizes and counts that do not match, values that are not finite, cells
/// of no area, bounds that exclude each other).
std::vector<Metric> HessianMetric(const SampledField& field, const HessianMetricOptions& options,
  HessianMetricReport& report, std::vector<Metric>* hessian = nullptr);

/// The intersection of two metrics by simultaneous reduction: the larger of the two in each
/// direction of the basis that diagonalises both.
Metric Intersect(const Metric& a, const Metric& b);

/// Alauzet's gradation with growth beta > 1 over the cells' edges (see Gradation), from point to
/// point until no metric changes by more than 1e-6 (or after 200 relaxations per edge); returns
/// the points refined.
int GradeMetric(const SampledField& field, double beta, std::vector<Metric>& m);

/// The integral over the cells of sqrt(det M), M given at the points and interpolated
/// log-Euclidean as the meshers do (each cell fanned into triangles; log sqrt(det M) is then
/// linear over each).
double MetricComplexity(const SampledField& field, const std::vector<Metric>& m);
}

#endif
