// The whole method, steps 1 to 7 (paper section 4.1), on a domain and a metric field:
//   1-4  pack rectangular cells on the corners, edges and faces; nodes at their centres
//   5    triangulate the nodes, constrained by the boundary, Delaunay in the metric
//   6    merge triangle pairs into quads by direction score
//   7    split every element into quads
// and, beyond the paper, smooth the quads without ever lowering the worst metric quality.
#ifndef aqmQuadMesher_h
#define aqmQuadMesher_h

#include "aqmDefectRepair.h"
#include "aqmMeshCheck.h"
#include "aqmQuadConversion.h"
#include "aqmQuadSmoothing.h"
#include "aqmRectanglePacker.h"

#include <functional>

namespace aqm
{
enum class OutputMode
{
  AllQuad = 0,      ///< step 7's all-quad mesh
  QuadDominant = 1, ///< step 6's quads and leftover triangles
  Triangles = 2     ///< step 5's anisotropic triangulation
};

struct QuadMesherSettings
{
  RectanglePackerSettings Packing;
  OutputMode Mode = OutputMode::AllQuad;
  MergeScore Score = MergeScore::Metric; ///< step 6's ranking
  /// Step 6, beyond the paper: longest augmenting path (in candidate edges) that re-pairs
  /// leftover triangles (0: the greedy matching alone), and what a triangle merged is worth against
  /// the scores (in [0, 1]) of the pairs a path makes and breaks (a path is taken when it gains;
  /// a negative cost takes every path found). Each leftover triangle makes a valence-3 node and
  /// three edges 0.58 times as long as their neighbours. Measured by BenchmarkMesher over eight
  /// seeds, depth 6 and cost 0.1 against none: edges in the metric band +0.003 to +0.008 (holes
  /// 0.898 to 0.905), irregular vertices -1.4 to +0.4 points, the worst metric scaled Jacobian the
  /// same or higher, the alignment's 90th percentile up to 1.2 degrees higher (fig11). Cost 0.2
  /// merges more triangles but took fig11's worst scaled Jacobian to 0.24 on one seed; every path
  /// (the cost < 0), depth 3: the 90th percentile up to 2.4 degrees higher.
  int AugmentDepth = 6;
  double AugmentTriangleCost = 0.1;
  /// Step 6, beyond the paper, a topological clean-up: leftover triangles move across
  /// neighbouring quads when the score gained plus ValenceCost for each irregular interior node of
  /// the quad-dominant mesh removed (less for each made) is positive (0: no moves; see
  /// MergeTriangles). Measured by BenchmarkMesher over eight seeds, 0.3 against 0: irregular
  /// vertices 5.7/7.9/6.5/0.3/9.9/5.3% to 5.3/7.3/6.2/0.3/8.9/4.8% (fig10/fig11/rect30/
  /// boundary_layer/holes/shock_band), the share in the metric band -0.006 to +0.002, the
  /// alignment median within +0.1 degrees and its 90th percentile -1.5 (holes) to +0.7. Larger
  /// costs (0.6, 1) found no more moves; 0.1 and 0.05 fewer (measured before lengths were taken
  /// in both nodes' units). Letting the augmenting paths count irregular nodes
  /// too, or moving triangles two quads at a time, removed hardly more (fig10 4.4% but its
  /// alignment median 5.8 degrees). In the all-quad mesh the split keeps irregular vertices apart
  /// (a midpoint of valence 4 between any two), so the usual clean-up there (edge rotations,
  /// diagonal collapses) finds nothing that gains: this one works before the split.
  double ValenceCost = 0.3;
  /// Step 6, beyond the paper, last: leftover triangles recut with up to three quads between
  /// them into quads when that removes at least three irregular vertices of the final mesh (see
  /// RecutLeftoverTriangles). Measured by BenchmarkMesher over eight seeds, on against off:
  /// irregular vertices fig11 6.5 to 6.2%, holes 6.8 to 6.5%, the thin band 4.2 to 3.3%, the
  /// alignment's 90th percentile 19.8 to 19.6, 27.3 to 27.4 and 25.7 to 25.1 degrees; fig10,
  /// rect30, the boundary layer and the cylinder unchanged, the airfoil's worst metric scaled
  /// Jacobian 0.50 to 0.53. At one million quads the merge takes 0.38 to 0.42 s instead of 0.24
  /// to 0.27 s. It runs in the quad-dominant mode too (that output shows it).
  bool RecutTriangles = true;
  /// Step 6, beyond the paper, after the recut: the node set's lattice defects repaired by local
  /// edits (see aqmDefectRepair.h; the packing's output keeps the nodes as packed).
  bool RepairDefects = true;
  DefectRepairOptions DefectRepair;
  /// All-quad mode: sweeps of aqmQuadSmoothing (0: none).
  int SmoothingIterations = 4;
  /// All-quad mode, before the smoothing: alignment sweeps (see aqmQuadSmoothing.h; 5 by default).
  AlignmentOptions Alignment;
  /// Smoothing moves boundary nodes along the input boundary.
  bool SlideBoundary = true;
  /// All-quad mode, with SmoothingIterations > 0: the edge-length repair that ends the smoothing
  /// (see aqmQuadSmoothing.h).
  bool RepairEdgeLengths = true;
  /// All-quad mode with SmoothingIterations > 0, after the smoothing: edge rotations at quads
  /// below the quality targets' minimum (see RotatePoorQuadEdges in aqmQuadSmoothing.h); like the
  /// smoothing's pattern search, they move nodes, so no smoothing means none.
  bool RotatePoorQuads = true;
  /// All-quad mode with SmoothingIterations > 0, after the smoothing and before the rotations:
  /// the repair of the alignment's count (see RepairAlignmentCount in aqmQuadSmoothing.h).
  bool RepairAlignment = true;
  /// Called from the calling thread with the stage's name and the fraction of the whole work done
  /// (packing 0 to 0.6, then triangulation, merge, split, smoothing sweeps up to 0.9); returning
  /// false aborts (MeshQuads throws Aborted). Replaces Packing.Packing.Progress.
  std::function<bool(const char* stage, double fraction)> Progress;
};

struct QuadMesh
{
  RectanglePacking Packing;
  MixedMesh Mesh;
  int MetricFlips = 0;
  int SmoothingMoves = 0;
  int Recuts = 0;                        ///< leftover triangles' regions recut (RecutTriangles)
  int Rotations = 0;                     ///< edges rotated at poor quads (RotatePoorQuads)
  int AlignmentMoves = 0;                ///< node moves of the alignment repair (RepairAlignment)
  DefectRepairReport Defects;            ///< what the repair of the lattice's defects did
  GlobalAlignmentReport GlobalAlignment; ///< all-quad mode: what the global solve did
  double PackSeconds = 0.0, TriangulateSeconds = 0.0, MergeSeconds = 0.0, SplitSeconds = 0.0,
         SmoothSeconds = 0.0;
};

/// Throws InputError (bad input, unrecoverable boundary segment) or Aborted.
QuadMesh MeshQuads(
  const Domain& domain, const MetricField& field, const QuadMesherSettings& settings);

/// For every boundary segment between consecutive boundary nodes (pair of node indices, smaller
/// first), the point half way along the input polyline between them.
std::map<std::pair<int, int>, Vec2> BoundaryMidpoints(
  const Domain& domain, const BoundaryPacking& boundary);
}

#endif
