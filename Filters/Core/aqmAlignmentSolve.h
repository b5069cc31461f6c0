// Beyond the paper: a global least-squares alignment of an all-quad mesh's edges with the metric's
// axes, the very last move of the smoothing. The local alignment sweeps (aqmQuadSmoothing.h) move
// one node at a time towards where its edges would be lattice edges; the shear a lattice takes
// between its defects spans many cells and they do not remove it (20 or 100 sweeps instead of 5
// left every median within 0.4 degrees; a larger weight on the angle made them worse). Here all
// free nodes move at once.
//
// Each edge (a, b), with the metric's frame at its midpoint, is asked to lie along its nearer axis
// e_k: its component across it over its length (its physical angle to the axis, to first order) is
// weighted by AlignmentWeight, its component along it by LengthWeight against the metric's size
// there (unit metric length); where the metric is isotropic only its length counts. Every free
// node is pulled to where it starts by Anchor, in its own metric units. The residuals are linear in
// the positions (frames, lengths and signs taken where the nodes start): each round is one sparse
// symmetric solve (Eigen's SimplicialLDLT; the same result for any thread count).
//
// The rounds: the angles are reweighted (robustly, by Cauchy's weights: an angle of slope t costs
// log(1 + (t / 0.1)^2), so that a lattice's misfit is taken up by few edges near its defects
// rather than spread as a shear over all: the median is what the quality measures), the edges of
// quads whose metric scaled Jacobian (the lower of the metric at the centroid's and of the mean of
// the nodes' metrics', the quality measure's; aqmMeshQuality.h) would fall below min(Guard, its
// value before - 0.01, but not below half its value before, so that no quad folds) are held to
// their vectors (three times harder each round, then their nodes
// fixed), and the edges that start in the metric band and would leave it get their lengths
// weighted three times more and are asked, from then on, for the metric length they start with
// (brought into [0.8, 1.25]) rather than 1 (see below). The last round with no such quad, after
// MinRounds and once no edge leaves the band (or after MaxRounds), is kept. Without one (larger
// meshes: fig10 at sizes x0.25 has 3 to 152 such quads in every round, the cylinder at x0.5 5 to
// 1544), up to 8 repair rounds start from the round with the fewest, with the nodes of its poor
// quads held where they start and the others adapting to them, then also those of the quads poor in
// the repair round before; the first repair round with none is kept, and if none is, nothing moves.
// So the quads keep their quality and the band its edges (to the slack of the centroid's metric
// moving with a quad). Before the repair rounds such meshes were left as they were: fig10 at x0.25
// alignment 2.0 / 13.9 -> 1.3 / 9.9 degrees with them, the cylinder at x0.5
// 1.6 / 16.7 -> 1.0 / 12.7 (in band 0.989 -> 0.982, metric scaled Jacobian min 0.541 -> 0.51;
// 1.3 / 10.1 and 0.9 / 11.1 with the boundary sliding below); the bundled sizes keep a round of
// the first kind. Nodes moved back to their start by a halving search instead (no new solve)
// touched 1002 of the cylinder's nodes, as its thin cells' neighbours turned poor, and 1.5% of its
// edges left the band.
//
// Edges leaving the band held near their start lengths, not at 1: asked for unit length ever
// harder, the edges of a row whose count of edges does not fit its length (between the defects of
// a lattice whose sizes grade) pushed their neighbours out of the band in turn; on the cylinder at
// sizes x0.25 with no node cap, the quads below their floor went from 115 in round 6 to 3002 in
// round 16 (whole rows of its layer sliding along the wall) and no round was kept (as without the
// length reweighting: then stable, but 1.25% of the edges left the band). Measured with aqmesh
// over seeds 1 to 4 (means; before -> after; fig10/fig11/rect30/holes/shock_band/cylinder/
// airfoil): alignment median 2.81/1.61/2.37/5.19/2.39/0.38/1.21 -> 2.34/1.42/1.50/4.28/1.95/0.19/
// 1.07 degrees, 90th percentile 29.1/24.2/30.0/28.5/32.7/3.3/11.1 -> 24.6/20.1/30.0/25.4/30.4/1.8/
// 8.5 (the airfoil now meets every target), share in the band +0.000 to +0.014, metric scaled
// Jacobian mean +0.003 to +0.012, its minimum over the four seeds 0.466/0.515/0.505/0.523/0.508/
// 0.552/0.418 -> 0.471/0.502/0.524/0.533/0.513/0.562/0.417; the boundary layer the same. With the
// start length not brought into a narrower range, fig11 kept no round (38 edges left the band, 33
// allowed); [0.75, 1.33] and [0.85, 1.18] gave about the same figures, [0.9, 1.11] medians up to
// 0.5 degrees higher.
//
// Cauchy's weights, against the square up to a slope of 0.05 and linear beyond (the default
// before; with the 1% band rule, fig10 and fig11 kept no round with Cauchy's until the edges
// leaving the band were held near their start lengths), seeds 1 to 4 (means; fig10/fig11/rect30/
// holes/shock_band/cylinder/airfoil): alignment median 2.34/1.42/1.50/4.28/1.95/0.19/1.07 ->
// 1.51/1.22/1.07/2.60/1.63/0.10/0.89 degrees (holes 2.56 to 2.66 on every seed), 90th percentile
// 24.6/20.1/30.0/25.4/30.4/1.8/8.5 -> 28.2/22.5/30.0/27.9/32.5/1.1/7.9, the band within 0.004,
// metric scaled Jacobian mean up to 0.005 lower; at sizes x0.25 (seed 1) the 90th percentile
// fig10 7.0 -> 4.2, fig11 3.4 -> 3.0, the band 4.2 -> 3.4, holes 12.2 -> 14.1. Scale 0.1: medians
// 1.64/1.29/1.20/3.02/1.80/0.13/0.96 (then; the scale was 0.08).
//
// The scale, 0.1 since the repair of the alignment's count (aqmQuadSmoothing.h) takes the edges
// a wider scale leaves just past 10 degrees: measured with aqmesh over seeds 1 to 8 against 0.08
// (means; fig10/fig11/holes/shock_band/cylinder/airfoil), the 90th percentile 20.1/12.9/23.4/10.8/
// 1.4/5.5 -> 19.4/11.9/22.8/10.2/1.7/5.6 degrees (the band within 10 on 7 seeds of 8, 4 before),
// the median 1.16/0.99/2.16/0.85/0.13/0.75 -> 1.32/1.07/2.36/0.88/0.14/0.78 (holes at most 2.56,
// 2.50 before); 0.12: 19.1/11.0/22.2/10.0 but holes' median up to 2.98, 0.15 and 0.2 up to 3.49 and
// 4.17 over seeds 1 to 4, against the target's 3; 0.04: every 90th percentile higher. The share in
// the band within 0.002, the metric scaled Jacobian's minimum within 0.03; of the 300 random
// inputs 79 poor either way (two in, two out), the band lower on 147 and higher on 92 (median 0,
// worst -0.015).
//
// Cost: each round assembles the normal equations edge by edge (one 4 x 4 block each) and
// factorises them (Eigen's SimplicialLDLT), its fill-reducing ordering computed only when the held
// nodes change: the cylinder at x0.5 (22,476 quads, 28 rounds) 13.8 -> 6.6 s end to end for the
// same mesh (3.1 s without the solve), the thin band at x0.25 4.6 -> 2.1 s (1.1 s without).
//
// Boundary nodes that the smoothing slides (GlobalSliding; not corners) slide here too: each
// moves along the boundary's tangent where it starts (held across it by a row of weight 30 in its
// metric units), then goes back onto the input boundary as far along it as it moved along the
// tangent, at most 0.3 of the arc to its nearer boundary neighbour (so neighbours keep their
// order). A boundary edge follows the boundary whatever the metric's axes: it keeps only a row
// asking for unit metric length along itself. When no round is kept with the boundary sliding, the
// solve runs again with it fixed; in that last attempt, if rounds without a poor quad let too many
// edges leave the band, the band's repair rounds follow (RepairBand; docs/mesh.md: 7 of the 300
// random inputs aligned, medians such as 6.3 -> 2.2 degrees; no bundled case at the default
// settings). Seeds 1 to 4, against fixed boundary nodes: alignment median fig10 2.97 -> 2.77,
// fig11 2.00 -> 1.62, airfoil 1.4 -> 1.2 degrees (90th percentile 14.1 -> 11.1), holes 5.07 ->
// 5.20, the others within 0.05; the band 0.001 to 0.008 lower. With length rows along the metric's
// axes on boundary edges too, rect30 kept no round (13 of its 810 edges left the band); without any
// row on them, fig10, fig11 and holes kept none.
//
// The polish (PolishAlignment): Cauchy's weights leave a lattice's misfit on few edges, some just
// past the targets' 10 degrees, in rows that the boundary or a defect holds, where a robust loss
// is flat. Where the 90th percentile is past 10 degrees after the rounds, one more solve with the
// square (no reweighting, the angle weighted 10 instead of 5, the boundary fixed, from the
// rounds' result, no quad's floor below the mesh's worst) spreads it over the rows beside them;
// it is kept only if the percentile and the share of edges past 10 degrees fall, the median
// stays within 2 degrees (or its value before) and the worst metric scaled Jacobian within 0.01
// (half of it below 0.02; or at least 0.5). Seeds 1 to 8 (aqmesh, without -> with): 90th percentile
// fig10 19.4 -> 17.2, fig11 11.9 -> 9.6 (within 10 degrees on 7 seeds of 8, 1 before; the
// eighth 10.02), the thin band 10.2 -> 9.0 (8, 7 before); medians 1.33/1.07/0.88 -> 1.43/1.41/0.86;
// holes never takes it (its median would pass 2 degrees), the layers never run it. Weight 5: the
// band 9.35, fig10's scaled Jacobian mean 0.937 against 0.944. A hinge (an angle within tan 6 or 8
// degrees costing nothing) did about as well where kept and no better (docs/limits.md).
//
// Isotropic edges are held to their vectors (the cross field's lattice stays: with a length row
// instead, the cylinder's far field fell from 0.89 to 0.77 of its edges within 10 degrees of
// radial), and a round is kept only if at most 1% of the edges left the band (with no such limit,
// the pipe of TestCurvatureLimit lost 0.037 of its band; with 0.2% most cases kept nothing).
//
// Measured (aqmesh, seed 1, before -> after; fig10/fig11/rect30/holes/shock_band/cylinder/
// airfoil): alignment median 4.7/3.6/2.9/9.3/6.7/0.2/2.7 -> 3.1/2.2/1.9/4.7/2.5/0.4/1.4 degrees,
// 90th percentile 26.7/24.2/30.0/27.8/34.0/4.3/20.3 -> 28.2/24.8/30.0/28.3/33.7/3.3/14.0, share in
// the band 0.955/0.972/0.942/0.913/0.962/0.941/0.995 -> 0.945/0.964/0.943/0.920/0.956/0.935/0.992,
// metric scaled Jacobian min 0.47/0.53/0.52/0.64/0.68/0.62/0.42 -> 0.47/0.47/0.52/0.50/0.59/0.52/
// 0.40; the boundary layer the same. The thin band at sizes x0.5 and x0.25: 4.2/26.2 -> 1.4/16.3
// and 2.4/18.7 -> 0.8/5.5 degrees, for 0.5 and 1.0 s more (one LDLT factorisation per round, 5 to
// 28 rounds). Plain least squares (no reweighting): medians 3.7/3.1/3.2/6.6/3.8/0.5 and 90th
// percentiles 24.3/19.8/30.0/25.0/30.4/5.8 (it spreads the misfit); RobustSlope 0.1: medians
// 4.2/3.6/2.5/5.2/2.9.
#ifndef aqmAlignmentSolve_h
#define aqmAlignmentSolve_h

#include "aqmQuadConversion.h"

#include <functional>
#include <string>
#include <vector>

namespace aqm
{
struct GlobalAlignmentOptions
{
  bool Enabled = true;
  bool Slide = true;            ///< boundary nodes that the smoothing slides slide in the solve too
  double AlignmentWeight = 5.0; ///< per unit of an edge's physical slope across its axis
  double LengthWeight = 1.0;    ///< per unit of metric length along its axis
  double Anchor = 0.05;         ///< per unit of metric displacement of a node
  double Guard = 0.5;           ///< floor of the metric scaled Jacobian (or its value before)
  /// The robust reweighting of the angles: Cauchy's, an angle of slope t weighted by
  /// 1 / (1 + (t / CauchyScale)^2) (its cost grows as log(1 + (t / c)^2), so that few edges take
  /// a lattice's misfit near its defects while the rest align), or Linear (the square up to
  /// RobustSlope, then linear), or none (plain least squares, RobustSlope 0 with Linear).
  enum class Robust
  {
    Cauchy = 0,
    Linear = 1
  };
  Robust Reweighting = Robust::Cauchy;
  double CauchyScale = 0.1;  ///< tan(5.7 deg)
  double RobustSlope = 0.05; ///< Linear: tan(2.9 deg), above it an angle costs linearly
  int MinRounds = 5;         ///< rounds of reweighting at least
  int MaxRounds = 20;        ///< rounds at most
  /// The most free nodes a solve moves (AlignGlobally and PolishAlignment leave a mesh with more
  /// as it is; SmoothQuads gives them a window of at most this many, below): the rounds'
  /// factorisations grow faster than the node count (fig11 at sizes x0.25, 26,452 quads: 3.6 s
  /// of 4.6; the cylinder at x0.25, 83,035 quads, with no cap: 59 s and 403 MB, 7 s and 87 MB
  /// without the solve).
  size_t MaxNodes = 30000;
  /// Past MaxNodes interior free nodes, instead of no solve, a solve on a window of at most
  /// MaxNodes of them (SmoothQuads), where the 90th percentile of the edges' angles is past
  /// WindowFromDegrees: the nodes with an edge more than WindowSeedDegrees off the metric's axes,
  /// the worst first, and their neighbours up to WindowRings rings out; the other nodes stay
  /// (0 rings: no window, such meshes are left as they are). The rounds visit only the edges and
  /// quads with a node the solve moves. The band's rule stays the mesh's: at most 1% of all its
  /// edges may leave the band (on a window, a looser share of the edges that move; the windows
  /// measured below lost at most 0.002 of the band). Measured (aqmesh, seed 1; without -> with;
  /// docs/mesh.md): the cylinder at sizes x0.25 (82,694 quads) alignment 0.47 / 7.42 -> 0.30 / 2.63
  /// degrees, metric scaled Jacobian min 0.58 -> 0.51, 7.8 -> 10.2 s, 87 -> 178 MB; the airfoil at
  /// x0.25 0.62 / 7.66 -> 0.47 / 3.34, 7.7 -> 10.9 s; one ring 2.83 on the cylinder, seeds past 10
  /// degrees 2.89 (six rings) and 3.93 (one).
  int WindowRings = 6;
  double WindowSeedDegrees = 5.0;
  /// No window where the 90th percentile of the edges' angles is within this (degrees): the
  /// solve's cost buys little there (without it, BenchmarkMesher's uniform square of a million
  /// quads, 90th percentile under 1 degree, took a window of 30,000 nodes: 8.1 s and 450 MB end
  /// to end instead of 5.6 s and 308 MB).
  double WindowFromDegrees = 5.0;
  /// When no round is kept because more than 1% of the edges left the band (and some round had
  /// no poor quad), rounds from the one where the fewest left, holding the ends of the edges that
  /// leave it where they start (that round's, then each repair round's), up to 8, the first
  /// within the limit kept. SmoothQuads turns it off in its first attempt when boundary nodes
  /// slide (there it changed meshes that the attempt with the boundary fixed aligns, mostly for
  /// the worse), so it runs in the last attempt only.
  bool RepairBand = true;
  /// The polish (PolishAlignment), when the rounds leave the 90th percentile of the edges' angles
  /// past PolishFrom degrees: a plain least-squares solve from their result, kept only if it
  /// lowers that percentile and the share of edges more than 10 degrees off, the median staying
  /// within max(PolishMedian, its value before) degrees and the worst metric scaled Jacobian
  /// within 0.01 of its value before (half of it, below 0.02; or at least Guard). The band is
  /// held as in the rounds (at
  /// most 1% of the edges may leave it).
  bool Polish = true;
  double PolishFrom = 10.0;   ///< the quality targets' 90th percentile
  double PolishMedian = 2.0;  ///< two thirds of the targets' median of 3 degrees
  double PolishWeight = 10.0; ///< the angle's weight in the polish (the rounds': AlignmentWeight)
};

/// What the solve did, for the user: whether it was asked for, the free nodes it saw, whether it
/// skipped them (more than MaxNodes), and the round it kept (0: none, the mesh as the smoothing
/// left it).
struct GlobalAlignmentReport
{
  bool Enabled = false;
  size_t FreeNodes = 0;
  size_t MaxNodes = 0;
  bool Skipped = false;
  /// Past MaxNodes: whether the solve moved a window of the free nodes, and how many it held.
  bool Windowed = false;
  size_t WindowNodes = 0;
  int Round = 0;
  /// The polish: the round its solve kept (0: it did not run or kept none) and whether the mesh
  /// took it.
  int PolishRound = 0;
  bool PolishKept = false;
  /// {"Enabled": ..., "FreeNodes": ..., "MaxNodes": ..., "Skipped": ..., "Windowed": ...,
  /// "WindowNodes": ..., "RoundKept": ..., "PolishRound": ..., "PolishKept": ...}
  std::string ToJson() const;
};

/// Boundary nodes that slide along the input boundary in the solve: each moves along the
/// boundary's tangent where it starts (its normal component held), then is put back on the
/// boundary by Place.
struct GlobalSliding
{
  /// Per node: the unit tangent of the boundary where it starts, zero for nodes that do not slide.
  std::vector<Vec2> Tangent;
  /// The point of the boundary a displacement t along the boundary from node v's start reaches
  /// (the displacement limited so that boundary nodes keep their order).
  std::function<Vec2(int v, double t)> Place;
};

/// Moves the nodes flagged in `movable` (the others stay) of the quads of `mesh`, and those that
/// `sliding` lets slide along the boundary; returns the round kept (0: nothing moved), and writes
/// what it did to `report` when given.
int AlignGlobally(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric,
  const std::vector<char>& movable, const GlobalAlignmentOptions& options = {},
  const GlobalSliding* sliding = nullptr, GlobalAlignmentReport* report = nullptr);

/// The polish after AlignGlobally's rounds (the boundary fixed): their Cauchy weights leave a
/// lattice's misfit on few edges, some of them just past the targets' 10 degrees, in rows the
/// boundary or a defect holds; the square spreads it (AlignGlobally with no reweighting, from
/// where the rounds left the nodes, or where they were if the rounds kept none). Run when the
/// 90th percentile (measured as aqmMeshQuality measures it, with the metric at the nodes) is past
/// options.PolishFrom, on an all-quad mesh of at most options.MaxNodes free nodes; kept under the
/// rule of GlobalAlignmentOptions::Polish, else the nodes go back. Returns whether the mesh took
/// it; writes PolishRound and PolishKept to `report` when given.
bool PolishAlignment(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric,
  const std::vector<char>& movable, const GlobalAlignmentOptions& options = {},
  GlobalAlignmentReport* report = nullptr);
}

#endif
