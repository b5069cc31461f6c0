// Step 3 of the method: rectangular cells packed over the faces by a physically based particle
// simulation (Shimada, Yamada, Itoh; section 4.3). The constants named below are in
// aqmInteriorPacking.cxx, each with a line on its value; BenchmarkPacking measures the
// alternatives.
//
// Each node i carries the frame of the packing metric at its position (aqmMetric.h: long side e1 of
// length h1, short side e2 of length h2). Everything is measured in the node's unit coordinates
// u = (d.e1 / h1, d.e2 / h2), in which the wanted cell is the unit square.
//
// Force field (ForceModel::Lattice, the default):
//  - repulsion: the bubble-mesh cubic (Shimada and Gossard 1995)
//        f(w) = 1.25 w^3 - 2.375 w^2 + 1.125   (f(1) = 0, f'(0) = 0, f'(1) = -1)
//    for w < 1 only (its attractive part, 1 < w < 1.5, compresses the lattice: measured), with w
//    the harmonic mean of the L^4 distances (|u1|^4 + |u2|^4)^(1/4) in i's and in j's units, whose
//    level sets are rounded squares (Levy and Liu's L^p "square bubbles"): the paper's
//    square-packing field "stretched" by the metric. The bubble mesh's rest length is the sum of
//    both bubbles' radii; here, likewise, the rest distance is the mean of both cells' extents
//    along the direction. Where sizes grade, a node's own units alone (as before) pushed its
//    neighbours on the coarser side out to their own rest length, a row too far: over eight seeds
//    (BenchmarkMesher) the final alignment median 5.3/5.7/0.9/11.0/2.4 to 4.5/4.0/0.6/8.8/1.5
//    degrees and its 90th percentile 29.5/27.3/12.4/28.9/22.7 to 25.1/22.7/7.6/26.6/24.7 on
//    fig10/fig11/boundary_layer/holes/shock_band, the boundary layer's elements over the metric
//    area 0.931 to 1.006, the share in the metric band +0.006 to +0.009 except on holes (0.903 to
//    0.895); the packing costs about 15% more;
//  - alignment: a weak pull (LatticeStiffness) of i towards the nearest of the eight lattice sites
//    around each neighbour j (unit offsets (+-1 or 0, +-1 or 0)), across the site's direction only,
//    fading out between LatticeFade and LatticeRange: it turns the lattice to the metric's axes
//    without changing its spacing (sizes vary, so the ideal distance is not exactly 1).
// ForceModel::Bubble is the repulsion alone. The force of j on i, f(w) grad_u w, is mapped back to
// physical space by the inverse unit transform, so the dynamics are the same in every cell's own
// units (invariant under scaling and anisotropy).
//
// Dynamics: point mass m and viscous damping c, m x'' + c x' = f (paper equation 6), integrated
// with classical fourth-order Runge-Kutta; fixed nodes (corners, boundary) do not move; a move that
// would leave the domain or cross its boundary is cancelled. Neighbour lists (within ListRadius)
// are kept while no node has moved by more than half their skin.
//
// Initial configuration: either
//  - Lattice (default): frontal insertion along the metric's axes (close to Gmsh's "packing of
//    parallelograms"), first from the walls of boundary layers (boundary nodes whose metric has
//    aspect ratio >= 4 with its long axis within 10 degrees of the wall: they lie on one row of
//    the lattice, so the rows grown from them agree; those nodes are not jittered), then from a
//    seed far from the boundary: a candidate at unit distance 1 along +-e1, +-e2 (from node i, in
//    the frame half way) is kept when it is inside and no node but i is within w < InsertClearance;
//    what it leaves empty, the population control fills from every node, boundary nodes included;
//  - Phase (default): as Lattice, but the seed's frontal insertion is replaced by the points of a
//    periodic global parametrization (aqmPhaseLattice.h) inserted where clear, then grown from
//    where they leave gaps. Frontal insertion from one seed follows the local axes step by step;
//    where the frames turn or the sizes grade, fronts that went round a region meet out of step and
//    leave a seam (a row shifted along its neighbour) that the relaxation turns into a row of
//    sheared cells, or defects; the phase lattice spreads that misfit over the whole domain.
//    Measured with BenchmarkMesher's cases (seeds 1 and 2, the cases where it applies: fig10,
//    fig11, rect30, holes_reentrant; docs/packing.md): alignment's 90th percentile at sizes x0.5
//    fig10 12.7 -> 9.2, fig11 8.8 -> 5.9 degrees; at x0.25 holes 14.0 -> 7.4, fig10 4.2 -> 2.3; at
//    the bundled sizes (seeds 1-4) medians and irregular vertices down a little (fig11 1.22 ->
//    1.05 deg, 7.6 -> 6.5%), the 90th percentile -1 to -2 deg on fig10 and fig11. It falls back to
//    Lattice where the metric is isotropic somewhere (the band's far field, the cylinder's, the
//    airfoil's), uniform (rect30, the boundary layer: the frontal lattice is exact) or its grid
//    would be too large (aqmPhaseLattice.h); PackedNodes says which;
//  - Quadtree (the paper's octree in 2D): the bounding box is split while a cell's metric area
//    exceeds QuadtreeSplitArea; one node per leaf centre inside the domain.
// The free nodes are then ordered along a Z-order curve (memory locality).
//
// Adaptive population control, every PopulationInterval steps during the first PopulationShare of
// the iteration budget: a node closer than RemoveDistance (w) to an earlier or fixed node is
// removed (overlap); a candidate at unit distance 1 along the axes of a node, or half way to a node
// across a gap wider than GapDistance, is added when no node is within InsertClearance. These
// distances are a pair's: in the tested node's (or candidate's) axes, each with the mean of both
// nodes' cell sizes along it, which is the forces' harmonic mean where the frames agree and the
// sizes grade in proportion (in one node's own units, nodes inserted where the sizes grade fast
// were removed again five steps later, over and over: Packer::Measure). A final clean-up
// (FinalRemoveDistance, FinalInsertClearance) and FinalRelaxation steps end the packing.
//
// Stop when the 99th percentile of a step's moves, in unit coordinates, is below ConvergedMove and
// the last population control changed at most QuietChanges of the nodes, or after
// MaximumIterations steps. Every step is deterministic: the result does not depend on the thread
// count.
#ifndef aqmInteriorPacking_h
#define aqmInteriorPacking_h

#include "aqmBoundaryPacking.h"
#include "aqmDomain.h"
#include "aqmMetric.h"

#include <functional>
#include <vector>

namespace aqm
{
enum class InitialConfiguration
{
  Lattice = 0,  ///< frontal insertion from the layers' walls, then from one seed
  Quadtree = 1, ///< the paper's octree in 2D
  Phase = 2     ///< Lattice with the seed's lattice replaced by the phase lattice, where it applies
};

/// The inter-cell force (see above).
enum class ForceModel
{
  Lattice = 0, ///< pull to the nearest of the eight lattice sites, plus bubble repulsion on overlap
  Bubble = 1   ///< the bubble-mesh cubic on the L^p distance
};

struct PackingOptions
{
  ForceModel Force = ForceModel::Lattice;
  int MaximumIterations = 200;
  int Seed = 1;
  InitialConfiguration Initial = InitialConfiguration::Phase;
  /// Called with a fraction in [0, 1] from the calling thread; returning false aborts
  /// (aqm::Aborted).
  std::function<bool(double)> Progress;
};

/// Node kinds, as written to the "Kind" arrays.
enum NodeKind
{
  Corner = 0,
  Boundary = 1,
  Interior = 2
};

struct PackedNodes
{
  std::vector<Vec2> X;
  std::vector<Frame> Frames; ///< packing frames (sizes of the packed cells)
  std::vector<int> Kind;
  int Iterations = 0;
  int InitialCount = 0;
  /// InitialConfiguration::Phase: the phase lattice's grid nodes (0: not used, and why).
  int PhaseGridNodes = 0;
  const char* PhaseStatus = "not asked for";
  double LastMove = 0.0; ///< 99th-percentile move of the last step, unit coordinates
  /// Wall time of the stages, seconds: initial configuration, dynamics (RK4 steps with frames and
  /// neighbour lists), population control, final clean-up.
  double InitialSeconds = 0.0, DynamicsSeconds = 0.0, PopulationSeconds = 0.0, FinalSeconds = 0.0;
};

/// The interior packing. `boundary` nodes are fixed; the interior ones are computed.
PackedNodes PackInterior(const Domain& domain, const std::function<Metric(Vec2)>& packingMetric,
  const BoundaryPacking& boundary, const PackingOptions& options);

}

#endif
