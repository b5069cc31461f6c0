// Beyond the paper, between steps 6 and 7: the packed node set's lattice defects repaired by local
// edits. Each leftover triangle of the quad-dominant mesh, and each interior node in other than
// four of its elements, is an irregular vertex of the all-quad mesh that the split makes (the split
// keeps every node's element count and puts a centre of degree 3 in each triangle). They mark
// where the packing's lattice has a defect; the matching cannot pair what the nodes do not allow.
// Here the nodes themselves change: around each such node a patch of elements (a few rings) is
// triangulated again, Delaunay in the metric and constrained by the patch's own boundary, and
// merged again (steps 5 and 6 on the patch alone) with the node deleted, or moved by a fraction
// of its cell along either axis of the metric. An edit is kept when it removes irregular vertices
// and the patch keeps its quads' quality and its edges' lengths, and when the patch, split and
// aligned by the global alignment solve with the elements around it (the region's boundary held),
// has no more edges more than 10 degrees off the metric's axes than before, but for a slack per
// vertex removed: without that check, edits that take a dislocation out of a lattice whose frames
// turn leave rows sheared further on (the thin band's 90th percentile 9.0 to 13.7 degrees).
// An edit that fails is tried again once with the patch's inner nodes relaxed towards the
// lattice the metric asks for (a deletion leaves a hole that the patch's nodes close; fig11's
// irregular vertices over eight seeds 5.24% to 5.00%), and no deletion may thin the whole mesh
// below 0.9 elements per metric area.
#ifndef aqmDefectRepair_h
#define aqmDefectRepair_h

#include "aqmQuadConversion.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace aqm
{
struct DefectRepairOptions
{
  /// Rings of elements around the edited node that make its patch.
  int Rings = 2;
  /// Rings around the patch that the alignment check takes besides (-1: no check).
  int CheckRings = 2;
  /// The check's slack: edges further than 10 degrees off the axes that an edit may add per
  /// irregular vertex it removes.
  int OffEdgesPerDefect = 2;
  /// The same for an edit tried again relaxed (it moves every inner node of its patch).
  int RelaxedOffEdgesPerDefect = 1;
  /// An edit that fails (removes no defect, or loses quality) is tried again with the patch's
  /// inner nodes relaxed towards the lattice the metric asks for: this many Gauss-Seidel sweeps
  /// (0: not tried again), each node moved by RelaxWeight of the way to the mean of its
  /// neighbours' offsets of one cell along the metric's axis nearer each side. A deletion leaves
  /// the sides next to the hole too long, a move the sides next to the node too short; the
  /// relaxation spreads that over the patch.
  int RelaxSweeps = 10;
  double RelaxWeight = 0.5;
  /// Edits that take elements off (deletions) may not take the mesh's elements below this share
  /// of its area in cells (nor below the share it starts with, if lower): relaxed, a deletion
  /// keeps its patch's sides within ShortEdge and LongEdge while it thins the patch (one of
  /// TestRandomInputs' meshes went to 0.83 of its metric area before this floor).
  double DensityFloor = 0.9;
  /// Meshes with more free nodes are left as they are: each patch meshed again costs 0.3 to 0.6 ms
  /// (five per candidate and their relaxed retries), fig11 at sizes x0.25 (6,600 nodes, 26k
  /// quads) 5.2 s in all.
  size_t MaxNodes = 10000;
  /// Sweeps over the candidates (the first visits every one, the next ones those near an edit).
  int Sweeps = 4;
  /// A move's length, in units of the node's cell (the metric's sizes at packing size, M/4).
  double MoveFraction = 0.3;
  /// An edit is kept only if the patch's lowest quad score (MetricScore) stays at or above the
  /// lower of its value before and this floor.
  double ScoreFloor = 0.3;
  /// Edges counted as too short or too long, in units of the cell (metric length at packing
  /// size): an edit may not add any.
  double ShortEdge = 0.6;
  double LongEdge = 1.5;
  /// Step 6's settings, for the patches (see MergeTriangles and RecutLeftoverTriangles).
  MergeScore Score = MergeScore::Metric;
  int AugmentDepth = 6;
  double AugmentTriangleCost = 0.1;
  double ValenceCost = 0.3;
  bool Recut = true;
};

struct DefectRepairReport
{
  int Before = 0;          ///< irregular vertices the all-quad mesh would have before the edits
  int After = 0;           ///< and after
  int Deleted = 0;         ///< nodes deleted
  int Moved = 0;           ///< nodes moved
  int Patches = 0;         ///< patches meshed again (edits tried)
  int AlignmentChecks = 0; ///< edits whose alignment was checked
  bool Skipped = false;    ///< more free nodes than MaxNodes
  std::string ToJson() const;
};

/// Edits `mesh` (the quad-dominant mesh of step 6; its first `fixedNodes` points are the boundary's
/// and are neither moved nor deleted) in place: nodes deleted or moved and the elements around
/// them made again. The result covers the same area, with the same boundary edges.
/// `boundaryMidpoints` (SplitToQuads' argument, for the fixed nodes' boundary edges): an edit is
/// not kept if the split of its patch has more quads not strictly convex than before. `corners`
/// (per fixed node, true at the domain's sharp corners): no patch reaches an element with one. An
/// edit near the airfoil's trailing edge (at sizes x0.5, 3.4 cells of its own size away) left a
/// quad there that the smoothing could not mend (the worst metric scaled Jacobian 0.52 to 0.38);
/// leaving every corner's patch alone took most of the gains on rect30 and holes (irregular
/// vertices 4.3 to 4.8% and 6.1 to 6.7%, seeds 1 to 4), whose corners are square.
DefectRepairReport RepairLatticeDefects(MixedMesh& mesh, int fixedNodes,
  const std::function<Metric(Vec2)>& metric, const DefectRepairOptions& options = {},
  const std::map<std::pair<int, int>, Vec2>& boundaryMidpoints = {},
  const std::vector<char>& corners = {});
}

#endif
