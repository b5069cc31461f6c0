// Thin cells along curved walls (beyond the paper): the metric is shortened along the boundary
// where its cells are too long for the wall's curvature.
//
// The split (paper section 4.5) puts the midpoint of every boundary edge of the quad-dominant mesh
// on the input boundary, off the edge's chord by its sagitta: s = (2L)^2 / (8 R) for quads of final
// length L along a wall of radius R. The quads at the midpoint have height h (the metric's size
// normal to the wall). Where the wall bulges into the domain (a hole's circle, an airfoil), the
// midpoint lies inside the domain and they fold once s approaches h, whatever the nodes' placement:
// a wall-resolved layer around a cylinder of radius 0.5, h = 1e-3 and L = 0.05 (aspect ratio 50)
// gives s = 2.5 h. Where the wall bulges out (a pipe seen from inside), the midpoint lies outside
// and the quads' sides at the wall turn by about 2 s / L, which the aspect ratio magnifies in
// metric space: the same layer inside a circle of radius 0.5 stays valid, but with 86% of its edges
// in the metric band and a metric scaled Jacobian mean of 0.88 (0.99 and 0.95 with the limit). No
// placement of nodes helps; the metric asks for cells too long for the wall.
//
// LimitBoundaryCurvature therefore limits the cells' length along the wall, as MMG and Gmsh
// intersect a user's metric with a geometric one: at every boundary vertex v that is not a corner
// and where the cells' spacing along the wall (below) exceeds it, the length L_v of the quads is at
// most the one whose sagitta is SagittaRatio * h_v (h_v the metric's size along the wall's normal
// at v):
//   s(L) = (theta / 2) L max(1, L / l)   (theta the vertex's turning angle, l the mean length of
//                                          its two segments),
// which is the smooth L^2 / (2 R) with R = l / theta when the cells span several segments, and the
// kink's L theta / 2 when a cell is shorter than the segments of a coarsely drawn curve. Away from
// the wall the limit grows linearly, L_v + Growth * d at distance d from the nearest boundary point
// (a gradation in the manner of Borouchaki, Hecht and Frey, "Mesh gradation control", 1998), the
// limit interpolated along that point's segment as 1 / L (so that a segment between a limited and
// an unlimited vertex ends unlimited). The metric M becomes
//   M + a t t^T,  a >= 0 the smallest that spaces the boundary's cells at most L apart along t
// (t the wall's direction, interpolated along the segment between its vertices' bisectors): its
// size along the wall's normal is unchanged. The boundary's cells are a unit apart in the
// packing's L^4 distance (aqmBoundaryPacking.h), 1 to 2^(1/4) times the metric's size along t
// (the latter at 45 degrees to its axes), so a is at least max(0, 1/L^2 - t^T M t) (the metric's
// size along t at most L; enough where t is an axis) and at most the a that makes that size
// L / 2^(1/4), found between the two by regula falsi. With the first alone, as before the
// boundary was spaced in L^4, the walls at an angle to the metric's axes got cells up to 1.19
// times longer than L: over 300 random inputs (TestRandomInputs 300 1) 12 folded at the default
// ratio and were meshed again (6 before the L^4 spacing, 7 now), and two wavy annuli at aspect
// ratios 10 and 20 had a metric scaled Jacobian minimum of 0.11 and 0.07 (0.60 and 0.52 before,
// 0.18 and 0.61 now); the airfoil's 0.36 (0.41 before, 0.46 now).
//
// Corners (turning angle above the feature angle) are nodes of the mesh and get no limit, but for
// sharp ones that the domain wraps around (a trailing edge, a wedge: the walls turn away from the
// domain by more than 100 degrees): there the cells wrap around the corner as around a wall of
// radius their distance from it (two walls' first cells and one quad of a right angle cover a
// corner up to a turn of 90 degrees where the cells are about as long as high; every re-entrant
// right-angled corner limited, measured worse on an earlier version: holes_reentrant's alignment
// median 9.3 -> 10.5 deg and irregular vertices 8.5 -> 10.1%; for layers, see below), and
// its kink limit applies, along the bisector of its walls. On an airfoil's layer (aspect ratio 40,
// a trailing edge turning by 168 degrees; Data/airfoil_layer.vtp) the worst quads at the trailing
// edge went from a metric scaled Jacobian of 0.25 to 0.42 (0.46 with the spacing in L^4). Corners
// the domain wraps around by 60 to 100 degrees (a right angle) are limited in the same way where a
// layer's cells could not wrap around them: four of the corner's cell heights out along the
// bisector into the domain, the metric spaces the cells across the bisector farther apart than
// the corner's arc there (its turn times that distance). A backward-facing step with a layer of
// aspect ratio 20 on each wall (Data/step_layers.vtp, the layers' metrics intersected, so that
// past the step's top corner the layer fans around it), seed 1, without -> with the limit: at
// sizes x0.25 the metric scaled Jacobian's minimum 0.21 -> 0.60 (at the corner; 0.26 and 17.7 s
// before the triangulation's flips were made to converge, the time spent in their cycle),
// at x0.5 0.49 -> 0.54, at x1 0.51 -> 0.54 (its mean 0.995 -> 0.989, the alignment's 90th
// percentile 0.4 -> 1.5 degrees, the band 0.995 either way). Every
// right-angled corner without that test (2026-12-24, seeds 1 to 4): holes_reentrant's alignment
// median 2.14-2.55 -> 2.87-3.56 degrees and its metric scaled Jacobian mean 0.911-0.929 ->
// 0.896-0.909, where cells about as long as high turn its corners unlimited. Corners that the
// domain wraps around by 30 to 60 degrees (a ramp's top corner) are limited only where the
// layer's cells across the bisector are more than ObliqueWrapFactor (4) times the corner's arc
// apart there: on a backward-facing ramp of 45 degrees with the step's layers
// (Data/ramp_layers.vtp; 5 to 8 times at sizes x1, so a factor of up to 5 would still limit it, 8
// would not), seed 1, without -> with: at x1 0.51 -> 0.55 (the worst quad 0.17 above the corner
// -> next to it; the 90th percentile 0.8 -> 1.6 degrees), at x0.5 0.37 -> 0.51 (at the corner);
// at x0.25 the cells there are less than four times the arc apart, so the corner is not limited
// (0.51; limited with a factor of 1, 0.60) (2026-12-24). Four rather than five leaves room for
// layers with somewhat shorter cells. With the right angles'
// threshold there (a factor of 1), 11 of the 300 random inputs changed, worse about as often as
// better (81 poor against 80); with 4, two (the worst quad 0.08 -> 0.15 on one, 0.512 -> 0.505
// and the band 0.809 -> 0.791 on the other); with 5 one (the first). Where no
// vertex has L_v below the cells' spacing along the wall, nothing starts a limit and the field is
// returned unchanged, so meshes that did not need it are the same bit for bit.
//
// Limits: the limit comes from the nearest boundary point alone, so it jumps where that point
// jumps (on the medial axis between two walls). A query looks for that point only as far as the
// limit could be below the cells' largest spacing there, (2^(1/4) h1 - min L_v) / Growth (0.25 to
// 0.3 us more per query than the field it limits on random points of a cylinder's layer, measured
// before the spacing was in L^4), and not at all where nothing is limited (the field is then the
// user's). Where the metric is isotropic it has no axes (the cross field gives them later,
// along the walls): its spacing there is its size. The L^4 length of M + a t t^T need not grow
// with a everywhere (it dips where the eigenvalues cross near t), so the a found always suffices
// but, rarely, is larger than the smallest that does (cells up to about 12% shorter than L).
#ifndef aqmCurvatureLimit_h
#define aqmCurvatureLimit_h

#include "aqmDomain.h"
#include "aqmMetricField.h"

#include <memory>

namespace aqm
{
struct CurvatureLimitOptions
{
  /// Largest sagitta of a quad-dominant boundary edge over the final quads' height at the wall
  /// (0: no limit). 1 is where the quads fold even with the best placement of their nodes.
  /// Measured on the bundled cylinder (aspect ratio 50) and stress cases up to aspect ratio 500
  /// (at a growth of 0.25): 1 folds; 0.5 gives valid meshes with metric SJ min 0.50-0.57 (but
  /// one of 0.275); 0.35 raises the minimum a little (0.51-0.61 over ten seeds) but takes the
  /// alignment's 90th percentile from 21 to 29 deg, for 15% more quads (docs/mesh.md).
  double SagittaRatio = 0.5;
  /// Growth of the limit per unit distance from the wall (the gradation; at least 1e-3). On the
  /// bundled cylinder over ten seeds at sizes x1, x0.7 and x0.5, 0.1 against 0.25: metric SJ min
  /// 0.50-0.57 against 0.275-0.57, alignment median 1.8-2.4 against 2.1-3.4 deg, 90th
  /// percentile 15-23 against 14-28 deg, irregular vertices 2.0-3.8 against 2.6-5.3%, for 7.5%
  /// more quads (the limit reaches farther: from 0.022 at the wall it meets the asked size
  /// 0.35 from it instead of 0.12). 0.15 gave a minimum of 0.30 at x0.5, 0.5 one of 0.22 (rows
  /// ending at the wall where the columns thin out fast), 1 and 2 a lower band (0.96) and minimum
  /// (0.40).
  double Growth = 0.1;
  /// Boundary vertices turning by more than this (degrees) are corners: no limit there, but at
  /// the sharp ones and the right angles a layer wraps around (see the header).
  double FeatureAngle = 30.0;
};

struct CurvatureLimitReport
{
  int LimitedVertices = 0;  ///< boundary vertices where the limit is below the cells' spacing
  double SmallestRatio = 1; ///< smallest limit over the cells' spacing along the wall, at those
  double SagittaRatio = 0;  ///< the options' SagittaRatio the limit was made with
};

/// The field limited along curved walls, or `base` itself when the limit changes it nowhere.
std::unique_ptr<MetricField> LimitBoundaryCurvature(const Domain& domain,
  std::unique_ptr<MetricField> base, const CurvatureLimitOptions& options,
  CurvatureLimitReport* report = nullptr);
}

#endif
