/**
 * @class   vtkAnisotropicQuadMesher
 * @brief   Anisotropic all-quad meshing of a planar domain by close packing of rectangular cells
 *          (Shimada, Yamada and Itoh), steps 1 to 7.
 *
 * Input and metric: see vtkAnisotropicMeshingBase. The filter packs rectangular cells (as
 * vtkRectanglePacking), connects their centres by a triangulation constrained by the boundary and
 * Delaunay in the metric, merges triangle pairs into quads by a score measured in metric space (or
 * the paper's direction score Omega: MergeScore), splits every element into quads, aligns its
 * edges with the metric's axes and smooths it without lowering its worst metric quality.
 *
 * Output port 0: a vtkUnstructuredGrid in the input plane, counter-clockwise cells: VTK_QUAD only
 * in the ALL_QUAD mode (default; or the second-order quads OutputCellType asks for), VTK_QUAD and
 * VTK_TRIANGLE in QUAD_DOMINANT, VTK_TRIANGLE in TRIANGLES (the stages of the paper's Figures 10
 * and 11). Point data "Metric": the metric tensor
 * (9 components, final size, the size scale applied; the in-plane block M, zero XZ and YZ, and the
 * larger in-plane eigenvalue as ZZ) and "BoundaryLoop" (int: 0 at an interior point, k >= 1 on
 * the k-th boundary loop, the loops numbered by decreasing |area| as vtkGmshMeshWriter numbers its
 * physical groups "boundary_k": loop 1 is the outer boundary of a connected domain; for boundary
 * conditions) and "BoundaryCurve" (int: 0 at an interior point; at a boundary point, the curve of
 * the boundary edge that leaves it, the domain on its left, where the curves are the pieces of the
 * loops between the input's corners (turning by more than the smaller of FeatureAngle and
 * MaximumBoundaryTurn) and a loop with no corner or one is one curve;
 * numbered from 1 loop by loop, each loop from its lowest corner (smallest y, then x): a
 * rectangle's bottom, right, top and left sides are curves 1 to 4; vtkGmshMeshWriter writes them
 * as the groups "curve_c"; see Filters/Core/aqmBoundaryCurves.h). Cell data:
 * "MetricScaledJacobian", "PhysicalScaledJacobian", "EdgeLengthRatio", "Alignment". Field data
 * "MeshQuality" (JSON summary), "MeshValidity" (the result of the validity check, which the filter
 * enforces: an invalid mesh is an error, never an output), "Timings" (seconds per stage),
 * "GlobalAlignment" (JSON: whether the global alignment solve ran, its free nodes, whether it
 * skipped them past GlobalAlignmentMaxNodes or moved a window of them and how many, the round
 * it kept, the polish's round and whether it was kept) and "CleanUp" (JSON: the leftover
 * triangles' regions recut, the edges rotated at poor quads, the alignment repair's node moves)
 * and "BoundaryCurves" (JSON: per boundary curve its number, loop, edges and end points).
 * Output port 1: the packed cells, as the output of vtkRectanglePacking.
 *
 * Progress: the stage's name (SetProgressText) and its fraction, from the calling thread, within
 * the packing iterations and the smoothing sweeps too. Abort (AbortExecuteOn from a progress
 * observer, ParaView's Abort button) stops the packing or the smoothing at the next report and
 * leaves both outputs empty, without an error. The parallel loops use vtkSMPTools: with a VTK whose
 * default backend is Sequential (Debian's ParaView), set VTK_SMP_BACKEND_IN_USE=STDThread to use
 * every core; the result is the same for any thread count.
 *
 * @sa vtkRectanglePacking
 */
#ifndef vtkAnisotropicQuadMesher_h
#define vtkAnisotropicQuadMesher_h

#include "aqmFiltersModule.h" // for export macro
#include "vtkAnisotropicMeshingBase.h"

class vtkUnstructuredGrid;

class AQMFILTERS_EXPORT vtkAnisotropicQuadMesher : public vtkAnisotropicMeshingBase
{
public:
  static vtkAnisotropicQuadMesher* New();
  vtkTypeMacro(vtkAnisotropicQuadMesher, vtkAnisotropicMeshingBase);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OutputModes
  {
    ALL_QUAD = 0,
    QUAD_DOMINANT = 1,
    TRIANGLES = 2
  };

  enum MergeScores
  {
    METRIC_SCORE = 0, ///< a quad's squareness and alignment in metric space (default)
    PAPER_SCORE = 1   ///< the paper's direction score Omega (equations 10 and 11)
  };

  ///@{
  /**
   * Which stage to output on port 0. Default ALL_QUAD.
   */
  vtkSetClampMacro(OutputMode, int, ALL_QUAD, TRIANGLES);
  vtkGetMacro(OutputMode, int);
  ///@}

  ///@{
  /**
   * The cells of the all-quad mesh: VTK_QUAD (default), VTK_QUADRATIC_QUAD (8 nodes: a node at
   * the middle of every edge) or VTK_BIQUADRATIC_QUAD (9 nodes: and one at the centre), for
   * second-order finite elements. A boundary edge's middle node lies on the input boundary, half
   * way along it between the edge's ends, so the cells follow curved walls to second order; an
   * interior edge's is its midpoint; the centre is the transfinite centre (Filters/Core/
   * aqmQuadraticCells.h). The new nodes come after the corners (the edges' nodes, then the
   * centres) and carry the metric and BoundaryLoop / BoundaryCurve (the values of their boundary
   * edge; 0 inside); the quality arrays and summary measure the corners' quads. Cells whose map's
   * Jacobian is not positive on a 5 x 5 grid of points (curved sides bulging too far into thin
   * cells) are mended as folded quads are, with BoundarySagittaRatio halved up to three times (a
   * warning says so), and an error if they remain. Other values, or quadratic cells outside the
   * ALL_QUAD mode, are an error.
   */
  vtkSetMacro(OutputCellType, int);
  vtkGetMacro(OutputCellType, int);
  ///@}

  ///@{
  /**
   * Material interfaces: the name of a cell array of the input's polygonal cells (a background
   * mesh) whose whole numbers label regions (materials, subdomains). Each region is meshed with
   * the others' nodes on the interfaces between them shared (an interface's ends are corners
   * whatever their angle; its nodes do not slide): every output cell lies in one region, its label
   * in the cell array "Region", and the mesh is conforming across the interfaces
   * (Filters/Core/aqmRegions.h). A second-order cell's node on an interface lies on it, half
   * way between the edge's ends, as on the boundary. Default none (null, empty, "(none)" or
   * "None"): the cells' union is one domain. A missing array, one of more than one component or of
   * other than whole numbers, or regions without polygonal cells are an error.
   */
  vtkSetStringMacro(RegionArray);
  vtkGetStringMacro(RegionArray);
  ///@}

  ///@{
  /**
   * How triangle pairs are ranked for merging (step 6). Default METRIC_SCORE.
   */
  vtkSetClampMacro(MergeScore, int, METRIC_SCORE, PAPER_SCORE);
  vtkGetMacro(MergeScore, int);
  ///@}

  ///@{
  /**
   * Beyond the paper, step 6: the longest augmenting path (in candidate edges) that re-pairs
   * leftover triangles, each path taken only when the pairs it makes score better than those it
   * breaks, less a bonus for the two triangles it merges: fewer triangles, so fewer irregular
   * vertices and more edges in the metric band (docs/mesh.md). Default 6; 0: the greedy matching
   * alone.
   */
  vtkSetClampMacro(AugmentDepth, int, 0, 20);
  vtkGetMacro(AugmentDepth, int);
  ///@}

  ///@{
  /**
   * Beyond the paper, step 6, a topological clean-up: a leftover triangle moves across a
   * neighbouring quad (the quad re-paired, another triangle left over) when the new quad scores at
   * least 0.25 and the score it gains, plus this cost for each irregular node of the quad-dominant
   * mesh it removes (less for each it makes), is positive. Fewer irregular vertices in the final
   * mesh (docs/mesh.md). Default 0.3, meant for the metric merge score; 0 turns it off.
   */
  vtkSetClampMacro(ValenceCost, double, 0.0, 10.0);
  vtkGetMacro(ValenceCost, double);
  ///@}

  ///@{
  /**
   * Beyond the paper, step 6, last: two leftover triangles and up to three quads between them
   * are cut again into quads (strictly convex, metric corner sines of at least 0.3) when that
   * removes at least three irregular vertices of the final mesh: the triangles' centres and at
   * least one irregular node (docs/mesh.md). Default on.
   */
  vtkSetMacro(RecutTriangles, bool);
  vtkGetMacro(RecutTriangles, bool);
  vtkBooleanMacro(RecutTriangles, bool);
  ///@}

  ///@{
  /**
   * Beyond the paper, after step 6: the packed nodes' lattice defects repaired by local edits.
   * Around each interior node in other than four elements or in a leftover triangle, a patch is
   * triangulated and merged again with the node deleted or moved by 0.3 of its cell along either
   * metric axis; an edit is kept when it removes irregular vertices of the final mesh, keeps the
   * patch's quality and edge lengths, and aligns as well once split and solved with the elements
   * around it (docs/mesh.md). Meshes of more than 10,000 free nodes are left as they are. Default
   * on. The packed-cells output keeps the nodes as packed.
   */
  vtkSetMacro(RepairDefects, bool);
  vtkGetMacro(RepairDefects, bool);
  vtkBooleanMacro(RepairDefects, bool);
  ///@}

  ///@{
  /**
   * Beyond the paper, all-quad mode: sweeps that move nodes (boundary nodes along the boundary) to
   * align the edges with the metric's axes, never below a metric scaled Jacobian of 0.6 unless it
   * was lower before. Default 5; 0 turns them off.
   */
  vtkSetClampMacro(AlignmentSweeps, int, 0, 1000);
  vtkGetMacro(AlignmentSweeps, int);
  ///@}

  ///@{
  /**
   * Beyond the paper, all-quad mode: smoothing sweeps that never lower the worst metric scaled
   * Jacobian of a node's quads. Default 4; 0 turns them off.
   */
  vtkSetClampMacro(SmoothingIterations, int, 0, 1000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * Whether the alignment and the smoothing move boundary nodes along the input boundary
   * (corners stay). Default on.
   */
  vtkSetMacro(SlideBoundary, bool);
  vtkGetMacro(SlideBoundary, bool);
  vtkBooleanMacro(SlideBoundary, bool);
  ///@}

  ///@{
  /**
   * Beyond the paper, all-quad mode with smoothing: last, nodes with an edge outside the metric
   * band [1/sqrt 2, sqrt 2] move to bring their edges into it, never taking a quad's metric scaled
   * Jacobian below 0.75 (unless it was lower) nor an aligned edge more than 3 degrees off its
   * axis. Default on.
   */
  vtkSetMacro(RepairEdgeLengths, bool);
  vtkGetMacro(RepairEdgeLengths, bool);
  vtkBooleanMacro(RepairEdgeLengths, bool);
  ///@}

  ///@{
  /**
   * Beyond the paper, all-quad mode with smoothing: after it, each strictly convex quad whose
   * metric scaled Jacobian is below 0.3 tries the two other cuts of the hexagon it makes with a
   * neighbour (an edge rotation), made when both new quads are strictly convex and the worse of
   * the two rises by more than 0.05; the interior nodes around then move to raise their worst
   * quad. Boundary nodes stay. Default on.
   */
  vtkSetMacro(RotatePoorQuads, bool);
  vtkGetMacro(RotatePoorQuads, bool);
  vtkBooleanMacro(RotatePoorQuads, bool);
  ///@}

  ///@{
  /**
   * Beyond the paper, all-quad mode with smoothing: after the global alignment solve, a repair
   * of the alignment's 90th percentile. Each interior node with an edge more than 10 degrees off
   * the metric's axes moves while that brings more of its edges within 10 degrees. An edge within
   * the percentile at the start goes no further off than it was (or than 10 degrees); one beyond
   * it, which does not count in it, may. No edge leaves 3 degrees or the metric band, and the
   * node's quads keep a metric scaled Jacobian of min(0.6, their worst before). Default on. It
   * lengthens edges within the band, which raises the largest interpolation error on
   * fast-grading Hessian metrics (up to 24% on the bundled front): turn it off for error-driven
   * adaptation (README, Mesh adaptation).
   */
  vtkSetMacro(RepairAlignment, bool);
  vtkGetMacro(RepairAlignment, bool);
  vtkBooleanMacro(RepairAlignment, bool);
  ///@}

  ///@{
  /**
   * Beyond the paper, all-quad mode with smoothing: very last, one global least-squares solve
   * aligns the edges with the metric's axes (robustly: the misfit goes to few edges near the
   * lattice's defects), never taking a quad's metric scaled Jacobian below 0.5 (unless it was
   * lower) nor an edge out of the metric band. Default on; on meshes with more interior free
   * nodes than GlobalAlignmentMaxNodes it moves a window of at most that many, where the 90th
   * percentile of the edges' angles is past 5 degrees (GlobalAlignmentWindowRings).
   */
  vtkSetMacro(GlobalAlignment, bool);
  vtkGetMacro(GlobalAlignment, bool);
  vtkBooleanMacro(GlobalAlignment, bool);
  ///@}

  ///@{
  /**
   * Beyond the paper, after the global alignment solve, when the 90th percentile of the edges'
   * angles to the metric's axes is still past 10 degrees: a plain least-squares solve from its
   * result spreads the misfit its robust weights left on few edges (some just past 10 degrees),
   * kept only if it lowers that percentile and the share of edges more than 10 degrees off, the
   * median stays within 2 degrees (or its value before) and the worst metric scaled Jacobian
   * within 0.01 of its value before (or at least 0.5). Default on; nothing without
   * GlobalAlignment.
   */
  vtkSetMacro(AlignmentPolish, bool);
  vtkGetMacro(AlignmentPolish, bool);
  vtkBooleanMacro(AlignmentPolish, bool);
  ///@}

  ///@{
  /**
   * The most free nodes the global alignment solve moves (default 30,000): larger meshes get a
   * window of at most that many (GlobalAlignmentWindowRings). Its cost grows faster than the node
   * count: the cylinder at sizes x0.25 (83,035 quads then) took 59 s and 403 MB with all of its
   * nodes (7 s and 87 MB without the solve; measured before Cauchy's weights); today (82,694
   * quads) with a window of 30,000, 10.2 s and 178 MB, alignment 0.30 / 2.63 degrees against
   * 0.47 / 7.42 without the solve.
   */
  vtkSetClampMacro(GlobalAlignmentMaxNodes, int, 0, VTK_INT_MAX);
  vtkGetMacro(GlobalAlignmentMaxNodes, int);
  ///@}

  ///@{
  /**
   * On meshes with more interior free nodes than GlobalAlignmentMaxNodes, where the 90th
   * percentile of the edges' angles to the metric's axes is past 5 degrees, the global alignment
   * solve moves a window of at most that many: the nodes with an edge more than 5 degrees off,
   * the worst first, and their neighbours up to this many rings out; the other nodes stay.
   * 0: no window, such meshes skip the solve. Default 6.
   */
  vtkSetClampMacro(GlobalAlignmentWindowRings, int, 0, 1000);
  vtkGetMacro(GlobalAlignmentWindowRings, int);
  ///@}

  /// The mesh (port 0).
  vtkUnstructuredGrid* GetOutput();
  /// The packed cells (port 1).
  vtkPolyData* GetPackedCells();

  /// How many times a mesh whose only flaw is quads folded at the boundary is made again, each
  /// time with the limit along curved walls (BoundarySagittaRatio) halved; see RequestData.
  static constexpr int MaximumCurvatureRetries = 3;

protected:
  vtkAnisotropicQuadMesher();
  ~vtkAnisotropicQuadMesher() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The base's check, ValenceCost and OutputCellType.
  void CheckProperties() const override;

  int OutputMode = ALL_QUAD;
  int OutputCellType = 9; // VTK_QUAD
  char* RegionArray = nullptr;
  int MergeScore = METRIC_SCORE;
  int AugmentDepth = 6;
  double ValenceCost = 0.3;
  bool RecutTriangles = true;
  bool RepairDefects = true;
  int AlignmentSweeps = 5;
  int SmoothingIterations = 4;
  bool SlideBoundary = true;
  bool RepairEdgeLengths = true;
  bool RotatePoorQuads = true;
  bool RepairAlignment = true;
  bool GlobalAlignment = true;
  bool AlignmentPolish = true;
  int GlobalAlignmentMaxNodes = 30000;
  int GlobalAlignmentWindowRings = 6;

private:
  vtkAnisotropicQuadMesher(const vtkAnisotropicQuadMesher&) = delete;
  void operator=(const vtkAnisotropicQuadMesher&) = delete;
};

#endif
