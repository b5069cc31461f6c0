// Beyond the paper: smoothing after the conversion to quads. The splitting leaves poorly shaped
// quads around the leftover triangles and, where a boundary midpoint is moved onto a curved input
// boundary, quads that may even be non-convex. Each interior node moves towards the mean of its
// edge neighbours only when that raises the worst quality of its quads (by more than 3e-5; by any
// amount while that worst is not positive), the quality being the scaled Jacobian in metric space
// (the minimum over the corners of the sine of the corner angle, after the quad is mapped by
// M^(1/2) at its centroid): a move never lowers the worst quality, so a valid mesh stays valid and
// an invalid quad is pushed towards validity. Given the domain, boundary nodes slide along the
// input boundary (to the point half way, along it, between their two boundary neighbours), so they
// stay exactly on it; corners stay where they are.
#ifndef aqmQuadSmoothing_h
#define aqmQuadSmoothing_h

#include "aqmAlignmentSolve.h"
#include "aqmDomain.h"
#include "aqmQuadConversion.h"

#include <functional>

namespace aqm
{
/// Metric scaled Jacobian of a quad (negative when inverted or non-convex).
double MetricScaledJacobian(const std::array<Vec2, 4>& quad, const Metric& m);

/// Beyond the paper: sweeps that move each interior node to where its edges are closest to lattice
/// edges (in the node's metric frame, along the nearer principal axis, of a length whose harmonic
/// mean in the two end nodes' units is 1 (as the packing's forces measure; with the node's units
/// alone the thin band's share in the metric band was 0.902 over eight seeds, with both 0.927,
/// holes 0.895 to 0.890, the other cases within 0.002); errors
/// across the axis weighted by Weight times the squared physical slope, so by the physical angle),
/// with a weak pull to the start, and slide each boundary node that ends a row or a column to where
/// its one interior edge lies along the nearer axis (within the middle half of the arc between its
/// boundary neighbours). A move is accepted while the node's worst quad keeps a metric scaled
/// Jacobian of at least min(its value before, Guard). They run before the smoothing sweeps, with
/// the frames of their first sweep. Measured (BenchmarkMesher, "all" against "no alignment
/// sweeps"): alignment median 7.0/6.7/5.8/10.6/2.7 to 6.2/5.2/2.9/10.8/2.2 degrees and 90th
/// percentile 34.2/32.2/30.0/32.3/21.7 to 30.8/26.6/30.0/29.2/22.5 on fig10/fig11/rect30/holes/
/// shock_band, the worst metric scaled Jacobian 0.45/0.69/0.44 to 0.52/0.80/0.55 on fig10/
/// boundary_layer/holes (0.44 to 0.36 on fig11), the share in the metric band within -0.013 (shock
/// band) to +0.013 (fig11, holes). Before the boundary nodes slid, the same sweeps cost the
/// boundary layer's 90th percentile (12.7 to 16.1 degrees) and were off by default. Weight 1
/// instead of 0.5 aligns a little more and loses more of the band (rect30 0.905, shock band 0.877);
/// more than 5 sweeps change little. At one million quads they add about 0.4 s.
struct AlignmentOptions
{
  int Sweeps = 5;       ///< 0: no alignment
  double Anchor = 0.05; ///< pull to the start, relative to an edge's length weight
  double Weight = 0.5;  ///< weight of an edge's physical slope across its axis, against its length
  double Guard = 0.6;
  /// The global solve, the smoothing's very last move (aqmAlignmentSolve.h).
  GlobalAlignmentOptions Global;
};

/// Smooths the interior nodes of an all-quad mesh in place; returns the number of moves made.
/// With iterations > 0, last, a pattern search on the interior nodes of the quads whose metric
/// scaled Jacobian, measured as aqmMeshQuality measures it (the log-Euclidean mean of the corners'
/// tensors), is below 0.5: each node tries steps along its frame's axes and diagonals of 1/4, 1/8
/// and 1/16 of its mean edge length and takes the best that raises the worst quality of its quads,
/// until none does (20 moves at most), sequentially in node order. The smoothing's step towards the
/// neighbours' mean can leave such quads where it does not help (fig11: worst metric scaled
/// Jacobian over eight seeds 0.38 on average and 0.26 at least, to 0.46 and 0.39).
/// With iterations > 0 and repairLengths, very last, an edge-length repair: each interior node with
/// an edge outside the metric band [1/sqrt 2, sqrt 2] (measured as aqmMeshQuality measures it)
/// moves, by the same pattern search, while that raises the smallest margin of its edges inside
/// the band (in log units, up to 5%), its worst quad keeping a metric scaled Jacobian of
/// min(its value before, 0.75), each of its edges within 3 degrees of an axis staying so and each
/// within 10 degrees (the targets' tolerance) staying within 10.
/// Most edges out of the band are the leftover triangles' stars (the split joins a triangle's
/// centre to its edge midpoints by edges 0.58 times as long as the half-edges) and edges at the
/// boundary. Measured by BenchmarkMesher over eight seeds, on against off: the share in the band
/// 0.941/0.939/0.918/0.997/0.890/0.927 to 0.961/0.975/0.946/0.998/0.912/0.943 (fig10/fig11/rect30/
/// boundary_layer/holes/shock_band), the metric scaled Jacobian mean up to 0.007 lower, the
/// alignment median at most 0.2 degrees lower or higher, its 90th percentile up to 1.5 higher.
/// Nodes in more than 16 quads (none in the meshes the templates make) stay where they are.
/// With a domain, boundary nodes other than its corners (turning more than `featureAngle`) slide.
/// `progress`, when set, is called after each sweep with the fraction of sweeps done; `report`,
/// when set, receives what the global alignment solve did.
int SmoothQuads(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric, int iterations,
  const Domain* domain = nullptr, double featureAngle = 30.0,
  const std::function<void(double)>& progress = {}, const AlignmentOptions& alignment = {},
  bool repairLengths = true, GlobalAlignmentReport* report = nullptr);

/// Beyond the paper: a topological clean-up of the worst quads after the smoothing. Each quad whose
/// metric scaled Jacobian (measured as aqmMeshQuality measures it) is below 0.3, the quality
/// targets' minimum, tries the two other cuts of the hexagon it makes with each neighbour across an
/// edge (an edge rotation); the best is made when both its quads are strictly convex (so every
/// interior node stays in three quads or more), it raises the worse of the two by more than 0.05
/// and makes no edge twice. A pair with a quad that is not strictly convex is left alone. The
/// pattern search of SmoothQuads then moves the interior nodes around the new quads; up to three
/// passes. Boundary nodes stay where they are, so the boundary and its corners do not change. A
/// rotation can make irregular vertices: it is made only for quads this poor. Returns the rotations
/// made. An all-quad mesh only: with triangles it does nothing.
int RotatePoorQuadEdges(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric);

/// Beyond the paper: a repair of the alignment's count after the global alignment solve, aimed at
/// the 90th percentile of the edges' angles to the metric's axes (measured as aqmMeshQuality
/// measures it; T below is that percentile at the start, or 10 degrees if it is lower). Each
/// interior node in at most 16 quads with an edge more than 10 degrees off moves by the pattern
/// search of SmoothQuads while that brings more of its edges within 10 degrees, then those up
/// to T nearer. Guards:
/// - an edge no further off than T goes no further off than it was, or than 10 degrees;
/// - an edge further off than T (the tenth beyond the percentile) may go further off: how far off
///   it is does not count in the percentile;
/// - an edge within 3 degrees stays so, an edge in the metric band stays in it, and an edge whose
///   metric has axes keeps them;
/// - its quads keep a metric scaled Jacobian of min(0.6, their worst before).
/// So no edge crosses T or 10 degrees outwards: a percentile past 10 degrees can only fall, and
/// one within stays within. Up to 8 sweeps in node order; it runs whether the solve ran or not.
/// The global solve spreads its misfit robustly, leaving some edges just past the targets' 10
/// degrees, and rows of them kept off by a few edges further off still; this brings them in.
/// Measured (BenchmarkMesher, eight seeds, against the first form, which let no edge go further off
/// than it was): see docs/mesh.md. Returns the moves made. All-quad meshes only.
int RepairAlignmentCount(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric);
}

#endif
