// Metric fields: M(x) for any point of the domain, in the project's convention (aqmMetric.h).
//
// Interpolation is log-Euclidean: log M is interpolated linearly and exponentiated. It keeps M
// symmetric positive definite, interpolates sizes geometrically and does not "swell" (det of the
// interpolant never exceeds that of the data), which linear interpolation of M does at high
// anisotropy: halfway between two perpendicular 1:20 tensors, linear interpolation gives a nearly
// isotropic tensor whose size is about 1/sqrt(2) of the small one, log-Euclidean the isotropic
// tensor of the geometric mean size.
#ifndef aqmMetricField_h
#define aqmMetricField_h

#include "aqmBoxTree.h"
#include "aqmMetric.h"

#include <array>
#include <memory>
#include <vector>

namespace aqm
{
class MetricField
{
public:
  virtual ~MetricField() = default;
  /// The metric at p (p anywhere in the domain; outside it, the nearest data is extended).
  virtual Metric At(Vec2 p) const = 0;
};

class UniformMetricField : public MetricField
{
public:
  explicit UniformMetricField(const Metric& m)
    : M(m)
  {
  }
  Metric At(Vec2) const override { return this->M; }

private:
  Metric M;
};

/// Metric given at the vertices of a triangulated background mesh, interpolated linearly (in log
/// space) over each triangle.
class MeshMetricField : public MetricField
{
public:
  /// `leafSize`: bins and quadtree cells with more triangles are split (see Tree below); the
  /// field is the same, bit for bit, for any value (TestSpatialSearch).
  MeshMetricField(std::vector<Vec2> points, std::vector<std::array<int, 3>> triangles,
    const std::vector<Metric>& metrics, int leafSize = 16);
  Metric At(Vec2 p) const override;
  /// How many triangles At(p) scans (for the tests: a crowded bin's quadtree keeps it small).
  int Scanned(Vec2 p) const;

private:
  /// The triangle At(p) interpolates over (-1: none) and p's barycentric coordinates in it;
  /// `scanned` (if given) counts the triangles scanned.
  int Find(Vec2 p, double* bw, int* scanned) const;
  std::vector<Vec2> Points;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<Metric> LogMetrics;
  /// Scans triangles [begin, end) for the best minimum barycentric coordinate of p.
  void Scan(Vec2 p, const int* begin, const int* end, double& best, int& bestT, double* bw) const;
  /// Splits crowded bins into quadtrees (see At).
  void BuildTrees(int leafSize);

  // Triangles binned by their bounding boxes.
  Vec2 Lo;
  double Bin = 1.0;
  int Nx = 1, Ny = 1;
  std::vector<int> BinStart, BinTriangles;
  // A bin holding more than a few triangles (a background mesh graded by 100 and more: the
  // airfoil's held 260 on average where a query fell) is also split as a quadtree
  // (aqmBoxTree.h): a point inside the mesh lies in a triangle of its leaf. (Not proven for a
  // triangle so flat, its smallest angle a few ulps, that rounding decides its barycentric
  // coordinates' signs far beyond its widened box: the leaf may then pick another triangle that
  // holds p, as exact as the bin's choice; none such in the tests.)
  std::vector<int> BinTree; ///< per bin, its root in Tree or -1
  BoxTree Tree;
};

/// Metric given at scattered points (boundary points, interior vertices), spread over a regular
/// background grid by Laplacian smoothing (paper section 4.3; the data are Dirichlet conditions at
/// the grid nodes nearest to them), then interpolated bilinearly in log space. The smoothed
/// quantities are the long side's direction as a line field (cos 2t, sin 2t) and the logarithms of
/// the two sizes: smoothing log M itself would average differently oriented tensors into isotropic
/// ones.
class GridMetricField : public MetricField
{
public:
  GridMetricField(Vec2 lo, Vec2 hi, const std::vector<Vec2>& points,
    const std::vector<Metric>& metrics, int resolution = 128);
  Metric At(Vec2 p) const override;

private:
  Vec2 Lo;
  double Dx = 1.0, Dy = 1.0;
  int Nx = 1, Ny = 1; // nodes
  std::vector<Metric> LogMetrics;
};
}

#endif
