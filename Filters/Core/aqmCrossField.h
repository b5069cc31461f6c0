// Axes for the metric where it has none (beyond the paper).
//
// An isotropic metric (Frame::Isotropic) has no principal axes: every direction is one. The
// packing's lattice, the merge score and the alignment sweeps still take the axes of the tensor's
// eigen-decomposition, which are then an artefact: the x axis for an exact multiple of the
// identity, the rounding's noise for one that was composed or interpolated. Where a metric turns
// isotropic away from a layer (the far field around a cylinder, the cells of size 4 around a thin
// band), the lattice there then follows the x axis or no axis at all, and grains of rotated lattice
// meet with seams of irregular vertices; on a curved outer boundary no x-aligned lattice fits.
//
// OrientIsotropicRegions gives those regions the axes of a smooth cross field, as frame-field quad
// meshers do (Kowalski, Ledoux and Frey, "A PDE based approach to multidomain partitioning and
// quadrilateral meshing", 2012; Bommes et al., "Quad-mesh generation and processing: a survey",
// 2013): on a regular grid over the domain, the field's angle t is represented by (cos 4t, sin 4t),
// the same for the four directions of a cross, and fixed where the metric has axes (its long
// direction) and, where it does not, along the boundary (its tangent); elsewhere each component
// solves Laplace's equation (successive over-relaxation), and the angle at a point is a quarter of
// the argument of the bilinearly interpolated pair. An isotropic tensor of size h then becomes the
// tensor of sizes h (1 + 5e-9) and h (1 - 5e-9) along the field's axes: the same sizes to a
// relative 1e-8, well inside the isotropy tolerance (1e-6; the quality measure still finds no axes
// there), well above the rounding (1e-15), so that every decomposition returns the field's axes.
// Tensors with axes are returned as they are; a field with no isotropic tensor at any grid node, or
// with no tensor with axes there (isotropic everywhere: a Cartesian lattice measured better than a
// boundary-aligned one, aqmCrossField.cxx), is returned itself, so meshes that did not need this
// are the same bit for bit.
//
// Measured (eight seeds each): on the cylinder's layer (anisotropic at the wall, isotropic beyond
// 0.6 from it) irregular vertices 3.2% -> 2.2%, alignment median 0.4 -> 0.2 deg and p90 6.6 ->
// 4.3 deg, metric band 0.944 -> 0.941 (the far field was grains of x-axis and radial lattice; now
// rings; before the layer grew from its wall, aqmInteriorPacking.h: irregular 3.5% -> 1.9%,
// median 1.4 -> 0.6 deg, band 0.976 -> 0.987, metric scaled Jacobian mean 0.965 -> 0.977). On the
// thin band (isotropic beyond 10 from it, in a square) alignment median 9.3 -> 6.7 deg and SJ min
// 0.604 -> 0.625, but irregular vertices 5.0 -> 5.8% and SJ mean 0.958 -> 0.950: the field turns
// from the band's axes to the square's across the isotropic region, and the lattice takes
// dislocations to follow it.
//
// Limit: a tensor's axes repeat every 180 degrees, a cross's every 90, so the field's e1 turns by
// 90 degrees across some lines (on the cylinder, four rays), where the perturbations of the tensors
// on either side cancel: a mean of such tensors is isotropic to rounding, its decomposition's axes
// noise. Pointwise uses (the packing, the merge score, the sweeps' node frames) are unaffected; the
// smoothing's alignment guard falls back to a node's own tensor there, and the quality measure
// leaves such edges out anyway.
//
// Cost: the grid's metric queries (in parallel) and about 500 sweeps over its nodes (sequential):
// 0.11 s on the band and 0.14 s on the cylinder (40,000 nodes), whatever the mesh's size.
#ifndef aqmCrossField_h
#define aqmCrossField_h

#include "aqmDomain.h"
#include "aqmMetricField.h"

#include <memory>

namespace aqm
{
struct CrossFieldReport
{
  int GridNodes = 0;      ///< grid nodes inside the domain
  int IsotropicNodes = 0; ///< of those, where the metric is isotropic
  /// Over-relaxation sweeps until the largest residual was below 1e-6; 0 when the field is returned
  /// unchanged (no isotropic node, or no other).
  int Iterations = 0;
};

/// The field with axes given to its isotropic tensors, or `base` itself when it has none at the
/// grid's nodes. `resolution`: grid cells along the longer side of the domain's bounding box.
std::unique_ptr<MetricField> OrientIsotropicRegions(const Domain& domain,
  std::unique_ptr<MetricField> base, CrossFieldReport* report = nullptr, int resolution = 200);
}

#endif
