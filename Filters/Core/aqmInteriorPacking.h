// Step 3 of the method: rectangular cells packed over the faces by a physically based particle
// simulation (Shimada, Yamada, Itoh; section 4.3).
//
// Each node i carries the frame of the packing metric at its position (aqmMetric.h: long side e1 of
// length h1, short side e2 of length h2). Everything is measured in the node's unit coordinates
// u = (d.e1 / h1, d.e2 / h2), in which the wanted cell is the unit square.
//
// Force field. The bubble-mesh inter-cell force (Shimada and Gossard 1995), a cubic in the distance
// w with rest length 1 and cut-off 1.5,
//     f(w) = 1.25 w^3 - 2.375 w^2 + 1.125   (f(1) = f(1.5) = 0, f'(0) = 0, f'(1) = -1),
// is "stretched" into a square sub-field by measuring w not with the Euclidean norm of u but with
// the L^p norm, w = (|u1|^p + |u2|^p)^(1/p) (Levy and Liu's L^p "square bubbles"): its level sets
// are rounded squares, so the four edge neighbours (w = 1) and the four diagonal ones (w = 2^(1/p))
// settle on the square lattice, which in physical space is the wanted lattice of rectangles. The
// force of j on i, f(w) grad_u w, is mapped back to physical space by the inverse unit transform,
// so that the dynamics are the same in every cell's own units (scale and anisotropy invariant).
//
// Dynamics: point mass m and viscous damping c, m x'' + c x' = f (paper equation 6), integrated
// with classical fourth-order Runge-Kutta; fixed nodes (corners, boundary) do not move; a move that
// would leave the domain or cross its boundary is cancelled.
//
// Initial configuration: either
//  - Lattice (default): frontal insertion along the metric's axes from a seed far from the
//  boundary,
//    then from the boundary nodes (close to Gmsh's "packing of parallelograms"): a candidate at
//    unit distance 1 along +-e1, +-e2 is kept when it is inside and no node is within w <
//    InsertClearance;
//  - Quadtree (the paper's octree in 2D): the bounding box is split while a cell's metric area
//  exceeds
//    QuadtreeSplitArea; one node per leaf centre inside the domain.
//
// Adaptive population control, every PopulationInterval steps while the population still changes:
// a node closer than RemoveDistance (w) to an earlier or fixed node is removed (overlap); a
// candidate at unit distance 1 along the axes of a node that has no node within InsertClearance is
// added (gap).
//
// Stop when the largest move of a step, in unit coordinates, is below ConvergedMove and the last
// population control changed nothing, or after MaximumIterations steps.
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
  Lattice = 0,
  Quadtree = 1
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
  InitialConfiguration Initial = InitialConfiguration::Lattice;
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
  double LastMove = 0.0; ///< 99th-percentile move of the last step, unit coordinates
  /// Wall time of the stages, seconds: initial configuration, dynamics (RK4 steps with frames and
  /// neighbour lists), population control, final clean-up.
  double InitialSeconds = 0.0, DynamicsSeconds = 0.0, PopulationSeconds = 0.0, FinalSeconds = 0.0;
};

/// The interior packing. `boundary` nodes are fixed; the interior ones are computed.
PackedNodes PackInterior(const Domain& domain, const std::function<Metric(Vec2)>& packingMetric,
  const BoundaryPacking& boundary, const PackingOptions& options);

/// The L^p distance used by the force field (exposed for the statistics and the tests).
double SquareDistance(Vec2 u);
}

#endif
