// Steps 6 and 7 of the method (paper section 4.5): triangle pairs merged into quads in the order of
// a direction score, then every element split by the conversion templates into an all-quad mesh.
#ifndef aqmQuadConversion_h
#define aqmQuadConversion_h

#include "aqmMetric.h"
#include "aqmTriangulation.h"

#include <array>
#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace aqm
{
/// A mixed mesh of counter-clockwise quads and triangles over Points.
struct MixedMesh
{
  std::vector<Vec2> Points;
  std::vector<std::array<int, 4>> Quads;
  std::vector<std::array<int, 3>> Triangles;
};

/// The score Omega of a quad (paper equations 10 and 11): the mean over its sides of
/// k |u.v| where the side is along the long direction v = e1 of the metric at its midpoint (k the
/// aspect ratio there), and sqrt(1 - (u.v)^2) where it is across. Larger is better.
double DirectionScore(const std::array<Vec2, 4>& quad, const std::function<Metric(Vec2)>& metric);

/// Beyond the paper: the score measured in metric space, the quad mapped by the metric at its
/// centroid: its scaled Jacobian there (squareness; the minimum sine of its corners) times
/// (1 - mean angle of its sides to the nearer principal axis / 45 degrees). A lattice cell
/// scores 1. The paper's Omega rewards, at high aspect ratio, parallelograms whose "short" sides
/// are diagonals of the lattice (they are nearly parallel to the long direction and get its
/// weight); this one does not.
/// A quad with a corner sine below 0.3 there scores -1: it is not merged (its triangles split
/// better).
double MetricScore(const std::array<Vec2, 4>& quad, const std::function<Metric(Vec2)>& metric);

enum class MergeScore
{
  Metric = 0, ///< MetricScore (default)
  Paper = 1   ///< DirectionScore, the paper's Omega
};

/// Step 6: every interior, unconstrained edge whose two triangles form a strictly convex quad goes
/// in a priority queue by score; edges are deleted from the top, each deletion making one quad,
/// while both triangles are still free. Beyond the paper, with the metric score: a quad whose
/// corner lies between two boundary edges is a candidate only if that corner's metric sine is at
/// least 0.7 (the split flattens such a corner further); and with augmentDepth > 0 the matching
/// then grows along augmenting paths of at most that many candidate edges (two triangles left over
/// are re-paired along a chain of quads, each new pair a candidate), each path taken only when the
/// scores of the pairs it makes, less those of the pairs it breaks, plus triangleCost for each of
/// the two triangles it merges, are positive (triangleCost < 0: every path found is taken).
/// With valenceCost > 0, a topological clean-up follows: a leftover triangle t moves across a
/// neighbouring quad (u, w), t paired with u and w left over, when (t, u) scores at least 0.25 and
/// the score of (t, u) less that of (u, w), plus valenceCost for each irregular interior node
/// (degree other than 4) of the quad-dominant mesh it removes, less for each it makes, is
/// positive (the 0.25 and the default cost are meant for the metric score, in [0, 1]; the
/// paper's Omega grows with the aspect ratio); each leftover triangle
/// takes its best move, in sweeps until none gains (20 at most), then the augmenting paths run
/// again (moved triangles may meet). The split keeps the degrees of these nodes, so each is an
/// irregular vertex of the all-quad mesh, as is each leftover triangle's centre.
MixedMesh MergeTriangles(const std::vector<Vec2>& points,
  const std::vector<Triangulation::Triangle>& triangles, const std::function<Metric(Vec2)>& metric,
  MergeScore score = MergeScore::Metric, int augmentDepth = 0, double triangleCost = -1.0,
  double valenceCost = 0.0);

/// Irregular vertices of the all-quad mesh a recut of leftover triangles must remove: the two
/// triangles' centres and at least one irregular node. The triangles mark a defect of the lattice;
/// a recut that removes their centres alone moves its misfit into the sides of its quads, off the
/// metric's axes. Measured with aqmesh over seeds 1 to 8 against no recut (the runs of
/// BenchmarkMesher's spread), changes of the means before rounding (fig10/fig11/holes/thin band):
/// taking every recut that removes any, with up to two quads between the
/// triangles, irregular vertices -0.4/-1.6/-1.0/-1.0 points but the alignment's 90th percentile
/// +1.0/+1.2/+1.5/+5.0 degrees; with up to three, holes' median went to 13 degrees on one seed
/// (its global solve kept no round); at least three, up to three quads between: irregular
/// vertices 0.0/-0.3/-0.2/-0.9 points, the 90th percentile 0.0/-0.3/+0.1/-0.7. Asking besides
/// that the new quads' metric score be at least 0.3, or their new sides no further off the axes
/// than the sides they replace, kept almost none of the recuts.
constexpr int MinimumRecutGain = 3;

/// Beyond the paper: leftover triangles recut with the quads between them. Two leftover
/// triangles and the chain of up to maxQuads quads that joins them (through the quads' sides) make
/// a polygon with an even number of nodes, all on its boundary; it is cut again into quads whose
/// corners are its nodes (every such cut tried: 1, 3, 12 and 55 of them for 0 to 3 quads between).
/// A cut is a candidate when its quads are strictly convex, their corners' sines in metric space
/// (each quad mapped by the metric at its centroid) at least the merge's 0.3, a corner between
/// two boundary edges at least its 0.7, and its new sides not edges of the mesh already. It is
/// taken when it removes at least `minimumGain` (by default MinimumRecutGain) irregular
/// interior vertices from the all-quad mesh that SplitToQuads makes of this one: the two
/// triangles' centres, plus the nodes it brings to degree 4, less those it takes from 4 (the split
/// keeps the degrees). Per region the cut that removes most, then the best of its quads' lowest
/// metric score (MetricScore without its limit); regions the most removed first, in up to
/// `passes` passes. Returns the recuts made.
int RecutLeftoverTriangles(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric,
  int maxQuads = 3, int passes = 5, int minimumGain = MinimumRecutGain);

/// Step 7: one triangle to three quads, one quad to four, with a node at every edge midpoint and at
/// every element's centre (the mean of its edge midpoints; where a boundary midpoint moved onto the
/// input boundary leaves a sub-quad non-convex, the centroid of the region of centres that make
/// every sub-quad strictly convex). `boundaryMidpoints` gives, for a boundary edge (pair of node
/// indices, smaller first), the point half way along the input boundary between its nodes; the
/// other edges use the chord's midpoint.
MixedMesh SplitToQuads(
  const MixedMesh& mesh, const std::map<std::pair<int, int>, Vec2>& boundaryMidpoints);
}

#endif
