#include "aqmCrossField.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace aqm
{
namespace
{
/// Half the relative difference of the sizes an isotropic tensor is given along the field's axes.
constexpr double Perturbation = 5e-9;
/// The over-relaxation stops when no grid value's residual (its update before the over-relaxation
/// factor) exceeds this in a sweep.
constexpr double SweepTolerance = 1e-6;

/// A direction's cross, (cos 4t, sin 4t): the same for t, t + 90, t + 180 and t + 270 degrees.
Vec2 CrossOf(Vec2 d)
{
  const double t = 4.0 * std::atan2(d.y, d.x);
  return { std::cos(t), std::sin(t) };
}

enum NodeState : char
{
  Unknown = 0, ///< outside the domain, away from its boundary: no value
  Free = 1,    ///< inside, the metric isotropic: solved for
  Fixed = 2    ///< the metric's axes, or the boundary's tangent
};

class OrientedField : public MetricField
{
public:
  OrientedField(std::unique_ptr<MetricField> base, Vec2 lo, double cell, int nx, int ny,
    std::vector<Vec2> z, std::vector<char> state)
    : Base(std::move(base))
    , Lo(lo)
    , Cell(cell)
    , Nx(nx)
    , Ny(ny)
    , Z(std::move(z))
    , State(std::move(state))
  {
  }

  Metric At(Vec2 p) const override
  {
    const Metric m = this->Base->At(p);
    const Frame f = Decompose(m);
    if (!f.Isotropic())
    {
      return m;
    }
    const double t = this->AngleAt(p);
    const double h = std::sqrt(f.h1 * f.h2);
    Frame g;
    g.e1 = { std::cos(t), std::sin(t) };
    g.e2 = { -g.e1.y, g.e1.x };
    g.h1 = h * (1.0 + Perturbation);
    g.h2 = h * (1.0 - Perturbation);
    return Compose(g);
  }

private:
  /// A quarter of the argument of the bilinear interpolant (over the cell's corners that have a
  /// value).
  double AngleAt(Vec2 p) const
  {
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
    {
      return 0.0;
    }
    const double gx = std::min(std::max((p.x - this->Lo.x) / this->Cell, 0.0), this->Nx - 1.0);
    const double gy = std::min(std::max((p.y - this->Lo.y) / this->Cell, 0.0), this->Ny - 1.0);
    const int i = std::min(static_cast<int>(gx), this->Nx - 2);
    const int j = std::min(static_cast<int>(gy), this->Ny - 2);
    const double tx = gx - i, ty = gy - j;
    Vec2 z{ 0.0, 0.0 };
    for (int k = 0; k < 4; ++k)
    {
      const size_t n = static_cast<size_t>(j + k / 2) * this->Nx + i + k % 2;
      if (this->State[n] != Unknown)
      {
        const double w = (k % 2 ? tx : 1.0 - tx) * (k / 2 ? ty : 1.0 - ty);
        z = z + w * this->Z[n];
      }
    }
    return z.x == 0.0 && z.y == 0.0 ? 0.0 : 0.25 * std::atan2(z.y, z.x);
  }

  std::unique_ptr<MetricField> Base;
  Vec2 Lo;
  double Cell;
  int Nx, Ny;
  std::vector<Vec2> Z;
  std::vector<char> State;
};
}

std::unique_ptr<MetricField> OrientIsotropicRegions(
  const Domain& domain, std::unique_ptr<MetricField> base, CrossFieldReport* report, int resolution)
{
  CrossFieldReport local;
  CrossFieldReport& r = report ? *report : local;
  r = CrossFieldReport();
  const Vec2 lo = domain.GetLo(), hi = domain.GetHi();
  const double cell = std::max(hi.x - lo.x, hi.y - lo.y) / std::max(2, resolution);
  const int nx = std::max(2, static_cast<int>(std::ceil((hi.x - lo.x) / cell)) + 1);
  const int ny = std::max(2, static_cast<int>(std::ceil((hi.y - lo.y) / cell)) + 1);
  const size_t n = static_cast<size_t>(nx) * ny;
  auto at = [&](int i, int j) { return static_cast<size_t>(j) * nx + i; };
  auto point = [&](size_t k)
  {
    return Vec2{ lo.x + cell * static_cast<double>(k % nx),
      lo.y + cell * static_cast<double>(k / nx) };
  };

  // The metric's axes at the grid nodes inside, where it has them.
  std::vector<Vec2> z(n, Vec2{ 0.0, 0.0 });
  std::vector<char> state(n, Unknown);
  vtkSMPTools::For(0, static_cast<vtkIdType>(n),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType k = b; k < e; ++k)
      {
        const Vec2 p = point(k);
        if (!domain.Inside(p))
        {
          continue;
        }
        const Frame f = Decompose(base->At(p));
        state[k] = f.Isotropic() ? Free : Fixed;
        z[k] = f.Isotropic() ? Vec2{ 0.0, 0.0 } : CrossOf(f.e1);
      }
    });
  for (size_t k = 0; k < n; ++k)
  {
    r.GridNodes += state[k] != Unknown;
    r.IsotropicNodes += state[k] == Free;
  }
  // Nothing to orient, or nothing but the boundary to orient it by: a metric isotropic everywhere
  // keeps the x axis its decomposition gives (a Cartesian lattice). Measured with a uniform
  // isotropic size, boundary-aligned against Cartesian: irregular vertices 13.6% against 7.0%
  // on fig10's disk, 10.2% against 8.7% on holes_reentrant, 3.5% against 1.7% on the cylinder's
  // annulus, 3.6% against 5.0% on fig11's domain: the packing follows the turning of a field
  // around its singular points with many defects.
  if (r.IsotropicNodes == 0 || r.IsotropicNodes == r.GridNodes)
  {
    return base;
  }

  // The boundary's tangent at the corners of the cells it passes through (sampled every half cell:
  // a cell it only clips at a corner may be missed, its nodes then simply solved for), the mean of
  // the crosses of the segments there (near a corner that is not square they cancel in part),
  // unless the metric has axes at that node.
  std::vector<Vec2> tangent(n, Vec2{ 0.0, 0.0 });
  std::vector<int> count(n, 0);
  for (const Loop& loop : domain.GetLoops())
  {
    for (size_t s = 0; s < loop.size(); ++s)
    {
      const Vec2 a = loop[s], b = loop[(s + 1) % loop.size()];
      const Vec2 c = CrossOf(b - a);
      const int samples = 1 + static_cast<int>(std::ceil(2.0 * Norm(b - a) / cell));
      int lastCell = -1;
      for (int q = 0; q <= samples; ++q)
      {
        const Vec2 x = a + (static_cast<double>(q) / samples) * (b - a);
        const int i = std::min(nx - 2, std::max(0, static_cast<int>((x.x - lo.x) / cell)));
        const int j = std::min(ny - 2, std::max(0, static_cast<int>((x.y - lo.y) / cell)));
        if (static_cast<int>(at(i, j)) == lastCell)
        {
          continue;
        }
        lastCell = static_cast<int>(at(i, j));
        for (int k = 0; k < 4; ++k)
        {
          const size_t m = at(i + k % 2, j + k / 2);
          tangent[m] = tangent[m] + c;
          ++count[m];
        }
      }
    }
  }
  for (size_t k = 0; k < n; ++k)
  {
    if (count[k] > 0 && state[k] != Fixed)
    {
      state[k] = Fixed;
      z[k] = (1.0 / count[k]) * tangent[k];
    }
  }

  // Start from the nearest fixed value (breadth first, in grid order), then relax.
  {
    std::vector<char> seen(n, 0);
    std::deque<size_t> queue;
    for (size_t k = 0; k < n; ++k)
    {
      if (state[k] == Fixed)
      {
        seen[k] = 1;
        queue.push_back(k);
      }
    }
    while (!queue.empty())
    {
      const size_t k = queue.front();
      queue.pop_front();
      const int i = static_cast<int>(k % nx), j = static_cast<int>(k / nx);
      const int di[4] = { 1, -1, 0, 0 }, dj[4] = { 0, 0, 1, -1 };
      for (int d = 0; d < 4; ++d)
      {
        const int ii = i + di[d], jj = j + dj[d];
        if (ii < 0 || jj < 0 || ii >= nx || jj >= ny)
        {
          continue;
        }
        const size_t m = at(ii, jj);
        if (state[m] == Free && !seen[m])
        {
          seen[m] = 1;
          z[m] = z[k];
          queue.push_back(m);
        }
      }
    }
  }
  // Successive over-relaxation of Laplace's equation on the free nodes, neighbours without a value
  // left out (no flux through the domain's outside); the factor is the optimum for a square of
  // the grid's size.
  const double omega = 2.0 / (1.0 + std::sin(M_PI / std::max(nx, ny)));
  const int maxSweeps = 20 * std::max(nx, ny);
  for (r.Iterations = 1; r.Iterations <= maxSweeps; ++r.Iterations)
  {
    double change = 0.0;
    for (int j = 0; j < ny; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        const size_t k = at(i, j);
        if (state[k] != Free)
        {
          continue;
        }
        Vec2 sum{ 0.0, 0.0 };
        int m = 0;
        const size_t nb[4] = { i > 0 ? k - 1 : k, i + 1 < nx ? k + 1 : k, j > 0 ? k - nx : k,
          j + 1 < ny ? k + nx : k };
        for (const size_t q : nb)
        {
          if (q != k && state[q] != Unknown)
          {
            sum = sum + z[q];
            ++m;
          }
        }
        if (m == 0)
        {
          continue;
        }
        const Vec2 d = (1.0 / m) * sum - z[k];
        z[k] = z[k] + omega * d;
        change = std::max(change, std::max(std::fabs(d.x), std::fabs(d.y)));
      }
    }
    if (change < SweepTolerance)
    {
      break;
    }
  }
  r.Iterations = std::min(r.Iterations, maxSweeps);
  return std::unique_ptr<MetricField>(
    new OrientedField(std::move(base), lo, cell, nx, ny, std::move(z), std::move(state)));
}
}
