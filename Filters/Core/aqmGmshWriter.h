// Gmsh MSH 4.1 ASCII output of a planar mesh of quads and triangles, with a physical group per
// boundary loop and, when given, per boundary curve, for solvers that read Gmsh meshes (deal.II,
// FEniCS/dolfinx, MFEM). Written from the format's description in the Gmsh reference manual
// (section "MSH file format"); Gmsh itself is not linked.
//
// What is written, section by section:
//  - $MeshFormat "4.1 0 8" (ASCII, 8-byte size_t).
//  - $PhysicalNames: the 2D physical group 1 "domain" (every cell); per boundary loop k (k = 1, 2,
//    ...), the 1D physical group k "boundary_k" (its line elements); with boundary curves (the
//    mesh's BoundaryCurve values, below), per curve number c > 0 the 1D physical group "curve_c",
//    tags L + 1, L + 2, ... (L the number of loops) in increasing c. Physical tags are per
//    dimension in Gmsh, so "domain" and "boundary_1" both have tag 1. With regions (Region,
//    below), instead of "domain" the 2D groups "region_L", tags 1, 2, ... by increasing label L,
//    and after the curves' groups the 1D groups "interface_A_B" (A < B the labels of two regions
//    with edges between their cells), in increasing (A, B).
//  - $Entities. A loop is cut into pieces, the runs of its edges on one curve (a loop without
//    curves, or on one curve only, is one closed piece starting at its smallest node, as Gmsh
//    writes a closed curve). Per piece, in loop order, a point entity at its first node and a
//    curve entity from that point to the next piece's (a closed piece: "2 p -p"), in the physical
//    groups of its loop and of its curve (the loop's first: a reader that takes one physical tag
//    per entity sees the loops; a piece on curve 0, no curve, in its loop's only); one surface
//    entity 1 bounded by every curve entity (positive: the curves run with the surface's
//    orientation), in physical group 1. Point entities carry no physical group and no element. A
//    loop with curves starts at the first node, in its order from its smallest, whose curve differs
//    from its predecessor's.
//    With regions, a loop's pieces are also cut where the region of its edges' cells changes and
//    where an interface meets it; each interface is cut into pieces at the nodes where it meets
//    the boundary or other interfaces (closed ones start at their smallest node), each a curve
//    entity after the loops' in its "interface_A_B" group, running with region A on its left,
//    between point entities at its ends (after the loops' ones, for ends not on a loop); one
//    surface entity per region (tag = its group's), bounded by its loops' pieces (positive) and
//    its interfaces (positive where it is on their left, negative where on their right).
//  - $Nodes, one block per entity: each piece's first node on its point entity, the nodes between
//    its first and last on its curve entity (a block may be empty), the interior nodes on surface
//    1 in input order (that block is left out when there are none; with regions, on their cells'
//    region's surface, a block per surface).
//  - $Elements: per curve entity a block of 2-node lines (type 1), in loop order, each oriented as
//    the edge of its cell (the domain on its left: outer loops counter-clockwise, holes
//    clockwise), then the interfaces' lines; then the quads (type 3) and the triangles (type 2)
//    on surface 1 (with regions: surface by surface, each its quads then its triangles), nodes in
//    the input's (counter-clockwise) order. Second-order quads (SecondOrder, below): 3-node lines
//    (type 8: the ends, then the middle) and 8-node (type 16) or 9-node (type 10) quads (the
//    corners, the edges' middles, the centre: VTK's order); a boundary edge's middle node is on
//    its curve entity, the others on the surface.
//  - $Periodic, with PeriodicSource (below): a link per point entity whose node has a source on
//    a point entity, and per loop piece whose nodes other than its ends (the middles of its edges
//    too) all have their sources among another piece's, by one translation: "dim tag master",
//    the 4 x 4 affine transform by rows (16 numbers: the translation), then the node pairs
//    (image, source), the piece's ends paired with its master's ends by that translation. A
//    piece of one linear edge has no link (its ends' points have theirs). Every point with a
//    source must be in a link (else InputError): without BoundaryCurve a loop is one piece,
//    whose points cannot all be another piece's.
//
// Tags. Node tags are 1-based and follow the input's point order: the point of index i has tag
// i + 1 when every point is used by a cell (unused points are left out and the tags stay dense, in
// the same order). Cell c has element tag c + 1; the line elements follow, tags C + 1 ... (C the
// number of cells), loop by loop.
//
// Boundary loops: the edges used by one cell, chained by their direction. Each loop starts at its
// smallest node index; loops are numbered by decreasing |signed area| (loop 1 is the outer boundary
// of a connected mesh), ties by the smaller first node.
//
// Requirements (aqm::InputError otherwise, before anything is written): at least one cell; cells of
// 3 or 4 distinct, valid point indices, counter-clockwise in the xy plane (positive signed area; z
// is written as given); every edge shared by at most two cells, in opposite directions; every
// boundary node on one boundary loop only (the boundary does not touch itself); BoundaryCurve,
// when given, a value per point, >= 0 at the boundary points; SecondOrder, when given, a set per
// cell, quads only, all 8- or all 9-node, valid point indices, one middle node per edge (shared by
// its cells), none of them a corner, a centre or the middle of another edge.
#ifndef aqmGmshWriter_h
#define aqmGmshWriter_h

#include <array>
#include <functional>
#include <iosfwd>
#include <vector>

namespace aqm
{
/// A planar mesh given as is: points and cells of 3 or 4 point indices (Cells[c][3] < 0 marks a
/// triangle).
struct PlanarCellMesh
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::array<int, 4>> Cells;
  /// Optional, for second-order quads: per cell, the nodes at the middles of its edges 0-1, 1-2,
  /// 2-3, 3-0 and at its centre (-1: 8-node quads), written as Gmsh's 8-node (type 16) or 9-node
  /// (type 10) quads and the boundary as 3-node lines (type 8); every cell then a quad, all of
  /// one kind, each edge's node shared by the cells on it. Empty for linear cells.
  std::vector<std::array<int, 5>> SecondOrder;
  /// Optional: per point, the boundary curve (a number > 0; 0 for none) of the boundary edge
  /// leaving it (to the next node of its loop, the domain on the left), as
  /// vtkAnisotropicQuadMesher's "BoundaryCurve" array; empty for no curve groups. An edge on no
  /// curve (a boundary that a filter changed after the mesher) is in its loop's group only.
  std::vector<int> BoundaryCurve;
  /// Optional: per cell, the label of its region (material), as vtkAnisotropicQuadMesher's
  /// "Region" cell array; empty for one domain. With regions, each region is a surface entity
  /// and a 2D physical group "region_L", and the interfaces between regions are curves.
  std::vector<int> Region;
  /// Optional: per point, the point it is the periodic image of (-1: none), as
  /// vtkAnisotropicQuadMesher's "PeriodicSource" array: a master, itself no image; empty for
  /// none. Written as the $Periodic section (see above); needs BoundaryCurve.
  std::vector<int> PeriodicSource;
};

/// A closed chain of boundary edges, in the cells' direction (the domain on its left).
struct BoundaryLoop
{
  std::vector<int> Nodes;  ///< point indices; the edge i runs from Nodes[i] to Nodes[i + 1 mod n]
  double SignedArea = 0.0; ///< in the xy plane: > 0 counter-clockwise (outer), < 0 a hole
};

/// The boundary loops of `mesh`, ordered as in the file (see above). Throws aqm::InputError.
std::vector<BoundaryLoop> FindBoundaryLoops(const PlanarCellMesh& mesh);

/// The boundary loops of a mesh whose boundary edges run from p to next[p] (the mesh on their
/// left; next[p] < 0 where p is not on the boundary), xy(p) the point's coordinates, ordered and
/// numbered as FindBoundaryLoops does (it calls this): for a caller that knows its boundary edges
/// already (vtkAnisotropicQuadMesher's "BoundaryLoop" array). Throws aqm::InputError where a chain
/// does not close or runs into another one (two points with one successor), or there is no
/// boundary.
std::vector<BoundaryLoop> ChainBoundaryLoops(
  const std::vector<int>& next, const std::function<std::array<double, 2>(int)>& xy);

/// What WriteGmsh wrote.
struct GmshSummary
{
  int Nodes = 0;
  int Quads = 0;
  int Triangles = 0;
  std::vector<int> LoopEdges;  ///< line elements of loop k at index k - 1
  std::vector<int> Curves;     ///< the curve numbers, increasing (empty without BoundaryCurve)
  std::vector<int> CurveEdges; ///< line elements of each of them
  std::vector<int> Regions;    ///< the region labels, increasing (empty without Region)
  std::vector<std::array<int, 2>> Interfaces; ///< the interfaces' region labels, in group order
  std::vector<int> InterfaceEdges;            ///< line elements of each of them
  int PeriodicLinks = 0;                      ///< entities in the $Periodic section
};

/// Writes `mesh` as MSH 4.1 ASCII to `out`. Every check runs before the first byte is written
/// (aqm::InputError); write errors are left in the stream's state for the caller. Numbers are
/// written in their shortest form that reads back exactly, whatever the stream's locale and flags.
GmshSummary WriteGmsh(const PlanarCellMesh& mesh, std::ostream& out);
}

#endif
