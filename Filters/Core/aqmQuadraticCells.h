// Second-order quads from the all-quad mesh, for finite elements on curved boundaries: a node at
// the middle of every edge (8-node quads, VTK_QUADRATIC_QUAD) and, optionally, at the centre of
// every quad (9-node quads, VTK_BIQUADRATIC_QUAD).
//  - An interior edge's node is its midpoint.
//  - A boundary edge's node lies on the input boundary, half way along it between the edge's two
//    nodes (by arc length along the polyline, as the split's midpoints), so the cells follow a
//    curved wall to second order instead of cutting its chords; so does an interface's between
//    two regions.
//  - The centre is the transfinite (Coons) centre, half the mid-edge nodes' sum less a quarter of
//    the corners' sum: the bilinear centre where the sides are straight.
// The nodes are numbered after the mesh's points: the edges' nodes in the order of their edges
// (sorted by their smaller, then larger point), then the centres in quad order. Node order in a
// cell is VTK's (and Gmsh's): the corners, the nodes of edges 0-1, 1-2, 2-3, 3-0, the centre.
//
// The check: the Jacobian of each cell's map from [-1, 1]^2 is evaluated on a 5 x 5 grid of
// points (corners and edges included; a sample, not a proof); a cell where it is not positive at
// one of them is counted (a curved side bulging into its cell by about its height: the limit
// along curved walls, BoundarySagittaRatio R, keeps the bulge of a side to R / 4 of its cell's
// height, an eighth at the default 0.5).
#ifndef aqmQuadraticCells_h
#define aqmQuadraticCells_h

#include "aqmDomain.h"
#include "aqmQuadConversion.h"

#include <array>
#include <utility>
#include <vector>

namespace aqm
{
struct QuadraticQuads
{
  std::vector<Vec2> Points;              ///< the mesh's points, then the new nodes
  std::vector<std::array<int, 9>> Quads; ///< corners, edge nodes, centre (-1 for 8-node quads)
  /// Per new node (index Points.size() - NewNodes.size() + k): the mesh's edge it is on (its two
  /// points, a boundary edge as the cell runs along it), or the quad it is the centre of
  /// (first = -1, second = the quad).
  std::vector<std::pair<int, int>> NewNodes;
  std::vector<char> OnBoundary; ///< per new node: on a boundary edge
  int FoldedCells = 0;          ///< cells whose Jacobian is not positive somewhere on the grid
};

/// Throws InputError if `mesh` has triangles (quadratic cells are made from all-quad meshes
/// only). `domain` (the one the mesh was made on, its units) gives the boundary. With regions
/// (aqmRegions.h: `regions` and each quad's index among them, `quadRegion`), an edge between two
/// regions' quads is on an interface: its node lies half way along it, on the lower region's
/// loop, as a boundary edge's.
QuadraticQuads MakeQuadraticQuads(const MixedMesh& mesh, const Domain& domain, bool centres,
  const std::vector<Domain>* regions = nullptr, const std::vector<int>* quadRegion = nullptr);

/// The Jacobian determinant of the 8-node (centre < 0 in `ids`) or 9-node quad map at (xi, eta)
/// in [-1, 1]^2, nodes in VTK's order.
double QuadraticJacobian(
  const std::vector<Vec2>& points, const std::array<int, 9>& ids, double xi, double eta);
}

#endif
