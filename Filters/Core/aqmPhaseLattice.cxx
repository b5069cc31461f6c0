#include "aqmPhaseLattice.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <random>

#include "vtkSMPTools.h"

namespace aqm
{
namespace
{
constexpr double TwoPi = 2.0 * M_PI;
/// The bounding box's grid may have this many times MaxGridNodes.
constexpr double BoxGridFactor = 8.0;

using SparseMatrix = Eigen::SparseMatrix<double>;
using Ldlt = Eigen::SimplicialLDLT<SparseMatrix>;

/// The connection Laplacian of one lattice coordinate: `axis` 0 for u (frequency e1 / h1), 1 for v
/// (e2 / h2), two unknowns per node (the phase as a complex number). Each edge (i, j) adds
/// |S y_j - R y_i|^2, R the rotation by the phase the edge asks for, S the conjugation where j's
/// frame had to be turned to agree with i's.
SparseMatrix ConnectionLaplacian(const PhaseGraph& g, int axis)
{
  const int n = static_cast<int>(g.X.size());
  auto frequency = [&](int i)
  {
    const Frame& f = g.F[i];
    return axis == 0 ? (1.0 / f.h1) * f.e1 : (1.0 / f.h2) * f.e2;
  };
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(g.Edges.size() * 8 + 2 * static_cast<size_t>(n));
  std::vector<double> degree(n, 0.0);
  for (const auto& [i, j] : g.Edges)
  {
    // Frames more than 45 degrees apart (a nearly isotropic metric whose long axis swaps): one
    // end's u is the other's v, which these per-coordinate problems cannot say; such an edge
    // relates nothing.
    const double c1 = Dot(g.F[i].e1, g.F[j].e1);
    if (std::fabs(c1) < M_SQRT1_2)
    {
      continue;
    }
    const double s = c1 >= 0.0 ? 1.0 : -1.0;
    const double w = TwoPi * Dot(g.X[j] - g.X[i], 0.5 * (frequency(i) + s * frequency(j)));
    const double c = std::cos(w), sn = std::sin(w);
    // The block (j, i) is -S R, the block (i, j) its transpose.
    const double sr[2][2] = { { c, -sn }, { s * sn, s * c } };
    for (int a = 0; a < 2; ++a)
    {
      for (int b = 0; b < 2; ++b)
      {
        t.emplace_back(2 * j + a, 2 * i + b, -sr[a][b]);
        t.emplace_back(2 * i + b, 2 * j + a, -sr[a][b]);
      }
    }
    degree[i] += 1.0;
    degree[j] += 1.0;
  }
  for (int i = 0; i < n; ++i)
  {
    t.emplace_back(2 * i, 2 * i, degree[i]);
    t.emplace_back(2 * i + 1, 2 * i + 1, degree[i]);
  }
  SparseMatrix a(2 * n, 2 * n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

/// One coordinate's phase per node (unnormalised complex numbers); empty if a factorisation
/// failed.
std::vector<Vec2> SolvePhase(const PhaseGraph& g, int axis, const PhaseLatticeOptions& options)
{
  const int n = static_cast<int>(g.X.size());
  SparseMatrix a = ConnectionLaplacian(g, axis);
  // The smallest eigenvector by inverse iteration from a seeded random start. A small shift keeps
  // the matrix definite (a compatible field's smallest eigenvalue is near 0) and does not change
  // the eigenvectors.
  Eigen::VectorXd y(2 * n);
  {
    SparseMatrix shifted = a;
    for (int k = 0; k < 2 * n; ++k)
    {
      shifted.coeffRef(k, k) += 1e-6;
    }
    const Ldlt ldlt(shifted);
    if (ldlt.info() != Eigen::Success)
    {
      return {};
    }
    std::mt19937 random(options.Seed + static_cast<unsigned>(axis));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 2 * n; ++k)
    {
      y[k] = u(random);
    }
    y.normalize();
    for (int it = 0; it < options.Iterations; ++it)
    {
      y = ldlt.solve(y);
      y.normalize();
    }
  }
  // Ginzburg-Landau iterations, (A + mu I) y = mu y / |y|: the modulus pulled to 1 everywhere, so
  // that an incompatible field's misfit goes to point singularities instead of a modulus fading
  // out wherever the field is hardest to follow (the eigenvector alone proposed points over a
  // third of fig10's disk).
  if (options.Healing > 0.0)
  {
    for (int k = 0; k < 2 * n; ++k)
    {
      a.coeffRef(k, k) += options.Healing;
    }
    const Ldlt gl(a);
    if (gl.info() != Eigen::Success)
    {
      return {};
    }
    Eigen::VectorXd target(2 * n);
    for (int it = 0; it < options.HealingIterations; ++it)
    {
      for (int i = 0; i < n; ++i)
      {
        const double m = std::hypot(y[2 * i], y[2 * i + 1]);
        const double s = m > 0.0 ? options.Healing / m : 0.0;
        target[2 * i] = s * y[2 * i];
        target[2 * i + 1] = s * y[2 * i + 1];
      }
      y = gl.solve(target);
    }
  }
  std::vector<Vec2> out(n);
  for (int i = 0; i < n; ++i)
  {
    out[i] = { y[2 * i], y[2 * i + 1] };
  }
  return out;
}
}

PhaseOffsets ComputePhaseOffsets(const PhaseGraph& g, const PhaseLatticeOptions& options)
{
  PhaseOffsets out;
  const int n = static_cast<int>(g.X.size());
  if (n == 0)
  {
    return out;
  }
  // The two coordinates are independent problems: one per thread.
  std::vector<Vec2> phase[2];
  vtkSMPTools::For(0, 2, 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType axis = b; axis < e; ++axis)
      {
        phase[axis] = SolvePhase(g, static_cast<int>(axis), options);
      }
    });
  if (phase[0].empty() || phase[1].empty())
  {
    return out;
  }
  double floor[2];
  for (int axis = 0; axis < 2; ++axis)
  {
    double s = 0.0;
    for (const Vec2& z : phase[axis])
    {
      s += Dot(z, z);
    }
    floor[axis] = options.MinModulus * std::sqrt(s / n);
  }
  out.Offset.resize(n);
  out.Valid.resize(n);
  for (int i = 0; i < n; ++i)
  {
    const Vec2 pu = phase[0][i], pv = phase[1][i];
    out.Valid[i] = Norm(pu) >= floor[0] && Norm(pv) >= floor[1];
    out.Offset[i] = { std::atan2(pu.y, pu.x) / TwoPi, std::atan2(pv.y, pv.x) / TwoPi };
  }
  return out;
}

PhaseLattice ComputePhaseLattice(const Domain& domain, const std::function<Frame(Vec2)>& frameAt,
  const PhaseLatticeOptions& options)
{
  PhaseLattice out;
  const Vec2 lo = domain.GetLo(), hi = domain.GetHi();
  // The smallest short side, sampled.
  double smallest = 1e300;
  constexpr int samples = 48;
  for (int j = 0; j < samples; ++j)
  {
    for (int i = 0; i < samples; ++i)
    {
      const Vec2 p{ lo.x + (i + 0.5) / samples * (hi.x - lo.x),
        lo.y + (j + 0.5) / samples * (hi.y - lo.y) };
      if (domain.Inside(p))
      {
        smallest = std::min(smallest, frameAt(p).h2);
      }
    }
  }
  if (!(smallest < 1e300) || !(smallest > 0.0))
  {
    out.Status = "no sample inside the domain";
    return out;
  }
  const double step = smallest / options.Divisions;
  const double nxd = std::floor((hi.x - lo.x) / step) + 1.0;
  const double nyd = std::floor((hi.y - lo.y) / step) + 1.0;
  // The bounding box's grid, of which the nodes inside count (a domain with holes, or long and
  // thin along a diagonal, fills little of it).
  if (nxd * nyd > BoxGridFactor * options.MaxGridNodes)
  {
    out.Status = "grid too large";
    return out;
  }
  const int nx = static_cast<int>(nxd), ny = static_cast<int>(nyd);
  const Vec2 origin{ 0.5 * (lo.x + hi.x - (nx - 1) * step), 0.5 * (lo.y + hi.y - (ny - 1) * step) };
  PhaseGraph g;
  std::vector<int> index(static_cast<size_t>(nx) * ny, -1);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const Vec2 p{ origin.x + i * step, origin.y + j * step };
      if (!domain.Inside(p))
      {
        continue;
      }
      if (static_cast<int>(g.X.size()) >= options.MaxGridNodes)
      {
        out.Status = "grid too large";
        return out;
      }
      const Frame f = frameAt(p);
      if (f.Aspect() < options.MinAspect)
      {
        out.Status = "isotropic metric";
        return out;
      }
      index[static_cast<size_t>(j) * nx + i] = static_cast<int>(g.X.size());
      g.X.push_back(p);
      g.F.push_back(f);
    }
  }
  if (g.X.empty())
  {
    out.Status = "no grid node inside the domain";
    return out;
  }
  // Cells finer than the sampling found: the grid would not resolve their phases.
  double finest = 1e300;
  for (const Frame& f : g.F)
  {
    finest = std::min(finest, f.h2);
  }
  if (finest < 0.75 * smallest)
  {
    out.Status = "cells finer than the grid";
    return out;
  }
  // A uniform metric: the frontal insertion's lattice is exact already.
  bool uniform = true;
  for (size_t k = 1; k < g.F.size() && uniform; ++k)
  {
    const Frame &a = g.F[0], &b = g.F[k];
    uniform = std::fabs(std::fabs(Dot(a.e1, b.e1)) - 1.0) < 1e-12 &&
      std::fabs(a.h1 - b.h1) <= 1e-9 * a.h1 && std::fabs(a.h2 - b.h2) <= 1e-9 * a.h2;
  }
  if (uniform)
  {
    out.Status = "uniform metric";
    return out;
  }
  // Edges to the right and upper neighbours that do not cross the boundary (a hole's or a
  // re-entrant corner's two sides are not neighbours).
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const int a = index[static_cast<size_t>(j) * nx + i];
      if (a < 0)
      {
        continue;
      }
      const int right = i + 1 < nx ? index[static_cast<size_t>(j) * nx + i + 1] : -1;
      const int up = j + 1 < ny ? index[static_cast<size_t>(j + 1) * nx + i] : -1;
      for (const int b : { right, up })
      {
        if (b >= 0 && !domain.Crosses(g.X[a], g.X[b]))
        {
          g.Edges.emplace_back(a, b);
        }
      }
    }
  }
  const int n = static_cast<int>(g.X.size());
  const PhaseOffsets po = ComputePhaseOffsets(g, options);
  if (po.Offset.empty())
  {
    out.Status = "factorisation failed";
    return out;
  }
  struct Proposal
  {
    double Score;
    Vec2 X;
  };
  std::vector<Proposal> proposals;
  for (int i = 0; i < n; ++i)
  {
    if (po.Valid[i])
    {
      const Vec2 o = po.Offset[i];
      const Frame& f = g.F[i];
      proposals.push_back({ Dot(o, o), g.X[i] - (o.x * f.h1) * f.e1 - (o.y * f.h2) * f.e2 });
    }
  }
  std::stable_sort(proposals.begin(), proposals.end(),
    [](const Proposal& a, const Proposal& b) { return a.Score < b.Score; });
  for (const Proposal& p : proposals)
  {
    out.Points.push_back(p.X);
  }
  out.GridNodes = n;
  out.Status = "used";
  return out;
}
}
