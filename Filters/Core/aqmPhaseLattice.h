// Beyond the paper, the initial configuration's lattice from a periodic global parametrization
// (Ray, Li, Levy, Sheffer and Alliez, "Periodic global parameterization", 2006), in place of the
// frontal insertion from one seed.
//
// The frontal insertion steps one unit along the local axes from node to node; where the frames
// turn or the sizes grade, paths around a region disagree when they meet, and the packing starts
// with seams (a row of cells shifted along its neighbour) that the relaxation turns into rows of
// sheared cells. Here each of the two lattice coordinates is a phase: a unit complex number per
// node of a background grid, that turns by 2 pi per cell along its axis (frequency e1 / h1 for u,
// e2 / h2 for v, in the packing frame). The phases minimise, over the grid's edges, the squared
// difference between what each edge asks (the frequency, half in each end's frame, times the
// edge) and what they do: the smallest eigenvector of a connection Laplacian, one per coordinate.
// The misfit of a curved or graded field is spread over the whole domain instead of collected
// where fronts meet, and the defects a lattice must have come out as the phase's singularities
// (where its modulus vanishes). An eigenvector's sign is arbitrary: an edge whose frames' long
// axes disagree in sign relates one end's phase to the other's conjugate.
//
// The lattice points are where both phases are 0: each grid node proposes the point its phases
// place nearest (its unit offsets from it, -phase / 2 pi along each axis), and the packer inserts
// them in order of that offset (the nearest first) where clear. Nodes near a singularity (modulus
// below a fraction of the typical one) propose nothing.
//
// Not applicable (no points; the packer then grows its lattice from one seed, and Status says why)
// where the metric has no axes somewhere (an isotropic region: its frames are arbitrary), where it
// is uniform (the frontal lattice is exact), or where the grid, spaced by the smallest cell size
// (sampled on 48 x 48 points) over Divisions, would have more nodes than MaxGridNodes or would not
// resolve cells finer than the sampling found. The frames must be Frame's (e2 = e1 turned by +90
// degrees, as Decompose gives them): a sign flip is read from e1 alone. The solve reports no
// progress; MaxGridNodes bounds it (about 1.5 s on these machines).
//
// Measured, and not kept: a weight on grid edges across an axis (x4, x16: worse alignment);
// Gauss-Seidel sweeps in place of the exact Ginzburg-Landau solves (50 sweeps lost the gains at
// sizes x0.25, 1,000 kept them at a higher cost); one factorisation for both steps (a shift of
// 0.01: holes_reentrant's median 2.6 -> 2.7 deg over four seeds); the phases on the frontal
// lattice's own nodes, moved to their nearest lattice point (cheap, but holes at x0.25 10.8 deg,
// fig10 at x0.5 17.3); the long lines' phase integrated along a spanning tree (holes at x0.25
// 12.1 deg); a Healing of 0, 0.05, 1 or 4 instead of 0.25 (seeds 1 to 4: irregular vertices of
// fig10 / fig11 / holes_reentrant 4.7 / 6.3 / 6.8% at 0.25, 5.0 / 6.1 / 7.0 at 0, 5.3 / 6.4 / 6.9
// at 4; fig11's 90th percentile of alignment 15.8 deg at 0.25, 16.1 to 18.9 at the others): the
// count of irregular vertices does not follow the phases' healing.
#ifndef aqmPhaseLattice_h
#define aqmPhaseLattice_h

#include "aqmDomain.h"
#include "aqmMetric.h"

#include <functional>
#include <vector>

namespace aqm
{
struct PhaseLatticeOptions
{
  /// Grid nodes per smallest cell size (along its short side): the phase turns by at most
  /// 2 pi / Divisions from a grid node to the next. Measured (seeds 1 and 2, fig10, fig11, rect30,
  /// holes_reentrant at sizes x1, x0.5, x0.25): 1.5 keeps what 3 and 4 give (holes at x0.25:
  /// 90th percentile of alignment 7.6 deg against 7.3 and 8.1) at a quarter of the nodes; 1 lost
  /// nodes (fig10: elements over the metric area 0.98 to 0.92).
  double Divisions = 1.5;
  /// Largest number of grid nodes inside the domain (the bounding box's grid may have 8 times as
  /// many); beyond it no points. The two
  /// factorisations per coordinate grow faster than the node count (a square, 42,436 nodes:
  /// 5.0 s on one thread per coordinate; 18,248 nodes on fig11: 1.3 s).
  int MaxGridNodes = 20000;
  /// Every grid node must have a frame at least this anisotropic (nearly isotropic ones, as on
  /// fig11 where the boundary's directions meet, aspect 1.19, still have axes).
  double MinAspect = 1.001;
  /// Inverse iterations of the eigenvector.
  int Iterations = 40;
  /// The Ginzburg-Landau pull to unit modulus (added to the Laplacian's diagonal, whose entries
  /// are the node degrees, 4 inside) and its iterations (0: the eigenvector as it is).
  double Healing = 0.25;
  int HealingIterations = 50;
  /// Grid nodes whose modulus is below this share of the root mean square propose nothing.
  double MinModulus = 0.5;
  unsigned Seed = 1;
};

/// Nodes with their packing frames, and the edges between lattice neighbours.
struct PhaseGraph
{
  std::vector<Vec2> X;
  std::vector<Frame> F;
  std::vector<std::pair<int, int>> Edges;
};

/// Per node of the graph, its unit offsets (along e1, along e2) from the nearest point where both
/// phases are 0, each in [-1/2, 1/2]; Valid false near a singularity.
struct PhaseOffsets
{
  std::vector<Vec2> Offset;
  std::vector<char> Valid;
};

PhaseOffsets ComputePhaseOffsets(const PhaseGraph& graph, const PhaseLatticeOptions& options);

struct PhaseLattice
{
  std::vector<Vec2> Points; ///< the nearest first
  int GridNodes = 0;        ///< grid nodes inside the domain (0: not used)
  const char* Status = "";  ///< "used", or why not
};

PhaseLattice ComputePhaseLattice(const Domain& domain, const std::function<Frame(Vec2)>& frameAt,
  const PhaseLatticeOptions& options);
}

#endif
