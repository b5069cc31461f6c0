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

#include "aqmMetric.h"
#include "aqmPointGrid.h"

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
  MeshMetricField(std::vector<Vec2> points, std::vector<std::array<int, 3>> triangles,
    const std::vector<Metric>& metrics);
  Metric At(Vec2 p) const override;

private:
  std::vector<Vec2> Points;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<Metric> LogMetrics;
  // Triangles binned by their bounding boxes.
  Vec2 Lo;
  double Bin = 1.0;
  int Nx = 1, Ny = 1;
  std::vector<int> BinStart, BinTriangles;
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
