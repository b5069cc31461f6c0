#include "aqmMetricField.h"

#include "aqmError.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <limits>

namespace aqm
{
MeshMetricField::MeshMetricField(std::vector<Vec2> points,
  std::vector<std::array<int, 3>> triangles, const std::vector<Metric>& metrics, int leafSize)
  : Points(std::move(points))
  , Triangles(std::move(triangles))
{
  if (this->Triangles.empty() || metrics.size() != this->Points.size())
  {
    throw InputError("the background mesh has no triangle or no metric at its points");
  }
  this->LogMetrics.reserve(metrics.size());
  for (const Metric& m : metrics)
  {
    this->LogMetrics.push_back(Log(m));
  }
  Vec2 lo = this->Points[this->Triangles[0][0]], hi = lo;
  for (const auto& t : this->Triangles)
  {
    for (int v : t)
    {
      lo.x = std::min(lo.x, this->Points[v].x);
      lo.y = std::min(lo.y, this->Points[v].y);
      hi.x = std::max(hi.x, this->Points[v].x);
      hi.y = std::max(hi.y, this->Points[v].y);
    }
  }
  this->Lo = lo;
  const double w = std::max(hi.x - lo.x, 1e-300), h = std::max(hi.y - lo.y, 1e-300);
  this->Bin = std::sqrt(w * h / static_cast<double>(this->Triangles.size()));
  this->Nx = std::max(1, std::min(4096, static_cast<int>(std::ceil(w / this->Bin))));
  this->Ny = std::max(1, std::min(4096, static_cast<int>(std::ceil(h / this->Bin))));
  this->Bin = std::max(w / this->Nx, h / this->Ny);
  auto bx = [&](double x)
  { return std::min(this->Nx - 1, std::max(0, int((x - lo.x) / this->Bin))); };
  auto by = [&](double y)
  { return std::min(this->Ny - 1, std::max(0, int((y - lo.y) / this->Bin))); };
  std::vector<int> count(static_cast<size_t>(this->Nx) * this->Ny + 1, 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    if (pass == 1)
    {
      for (size_t c = 1; c < count.size(); ++c)
      {
        count[c] += count[c - 1];
      }
      this->BinStart = count;
      this->BinTriangles.assign(count.back(), 0);
    }
    for (size_t t = 0; t < this->Triangles.size(); ++t)
    {
      const auto& tri = this->Triangles[t];
      Vec2 a = this->Points[tri[0]], b = this->Points[tri[1]], c = this->Points[tri[2]];
      const int i0 = bx(std::min({ a.x, b.x, c.x })), i1 = bx(std::max({ a.x, b.x, c.x }));
      const int j0 = by(std::min({ a.y, b.y, c.y })), j1 = by(std::max({ a.y, b.y, c.y }));
      for (int j = j0; j <= j1; ++j)
      {
        for (int i = i0; i <= i1; ++i)
        {
          const size_t cell = static_cast<size_t>(j) * this->Nx + i;
          if (pass == 0)
          {
            ++count[cell + 1];
          }
          else
          {
            this->BinTriangles[this->BinStart[cell]++] = static_cast<int>(t);
          }
        }
      }
    }
  }
  // BinStart was advanced while filling: shift back.
  for (size_t c = this->BinStart.size() - 1; c > 0; --c)
  {
    this->BinStart[c] = this->BinStart[c - 1];
  }
  this->BinStart[0] = 0;
  this->BuildTrees(leafSize);
}

namespace
{
constexpr int TreeDepth = 12; ///< cells split down to this depth below their bin at most
}

void MeshMetricField::BuildTrees(int leafSize)
{
  std::vector<BoxTree::Box> boxes(this->Triangles.size());
  for (size_t t = 0; t < this->Triangles.size(); ++t)
  {
    const Vec2 a = this->Points[this->Triangles[t][0]], b = this->Points[this->Triangles[t][1]],
               c = this->Points[this->Triangles[t][2]];
    boxes[t] = { std::min({ a.x, b.x, c.x }), std::min({ a.y, b.y, c.y }),
      std::max({ a.x, b.x, c.x }), std::max({ a.y, b.y, c.y }) };
  }
  this->BinTree = this->Tree.AddBins(this->BinStart, this->BinTriangles, this->Nx, this->Ny,
    this->Lo, this->Bin, this->Bin, boxes, leafSize, TreeDepth);
}

inline void MeshMetricField::Scan(
  Vec2 p, const int* begin, const int* end, double& best, int& bestT, double* bw) const
{
  // Locals in the loop (the references would be stored to on every improvement).
  double m0 = best;
  int t0 = bestT;
  double w[3] = { bw[0], bw[1], bw[2] };
  for (const int* k = begin; k < end; ++k)
  {
    const auto& tri = this->Triangles[*k];
    const Vec2 a = this->Points[tri[0]], b = this->Points[tri[1]], c = this->Points[tri[2]];
    const double area = Cross(b - a, c - a);
    if (area == 0.0)
    {
      continue;
    }
    const double w0 = Cross(b - p, c - p) / area, w1 = Cross(c - p, a - p) / area;
    const double w2 = 1.0 - w0 - w1;
    const double m = std::min({ w0, w1, w2 });
    if (m > m0)
    {
      m0 = m;
      t0 = *k;
      w[0] = w0;
      w[1] = w1;
      w[2] = w2;
    }
  }
  best = m0;
  bestT = t0;
  bw[0] = w[0];
  bw[1] = w[1];
  bw[2] = w[2];
}

Metric MeshMetricField::At(Vec2 p) const
{
  double bw[3];
  const int bestT = this->Find(p, bw, nullptr);
  if (bestT < 0)
  {
    return Exp(this->LogMetrics[0]);
  }
  // Outside every triangle: clamp the weights onto the triangle.
  double w[3];
  double s = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    w[k] = std::max(0.0, bw[k]);
    s += w[k];
  }
  const auto& tri = this->Triangles[bestT];
  Metric l{ 0.0, 0.0, 0.0 };
  for (int k = 0; k < 3; ++k)
  {
    l = l + this->LogMetrics[tri[k]] * (w[k] / s);
  }
  return Exp(l);
}

int MeshMetricField::Scanned(Vec2 p) const
{
  double bw[3];
  int scanned = 0;
  this->Find(p, bw, &scanned);
  return scanned;
}

int MeshMetricField::Find(Vec2 p, double* bw, int* scanned) const
{
  auto bx = [&](double x)
  { return std::min(this->Nx - 1, std::max(0, int((x - this->Lo.x) / this->Bin))); };
  auto by = [&](double y)
  { return std::min(this->Ny - 1, std::max(0, int((y - this->Lo.y) / this->Bin))); };
  // Search the bin, then widening rings of bins, for the triangle with the best (largest) minimum
  // barycentric coordinate: inside when >= 0, else the nearest extension. Ties go to the first in
  // index order. A split bin's leaf holding p holds every triangle that contains p, in index
  // order, so it finds the same triangle when p is inside; otherwise the rings are searched.
  const int ci = bx(p.x), cj = by(p.y);
  double best = -std::numeric_limits<double>::infinity();
  int bestT = -1;
  bw[0] = 1.0;
  bw[1] = bw[2] = 0.0;
  auto scan = [&](const int* begin, const int* end)
  {
    this->Scan(p, begin, end, best, bestT, bw);
    if (scanned)
    {
      *scanned += static_cast<int>(end - begin);
    }
  };
  const size_t home = static_cast<size_t>(cj) * this->Nx + ci;
  if (this->BinTree[home] >= 0)
  {
    const BoxTree::Node& leaf = this->Tree.Locate(this->BinTree[home],
      { this->Lo.x + ci * this->Bin, this->Lo.y + cj * this->Bin }, this->Bin, this->Bin, p);
    const int* items = this->Tree.Items.data() + leaf.Start;
    scan(items, items + leaf.Count);
    if (!(best >= 0.0))
    {
      best = -std::numeric_limits<double>::infinity();
      bestT = -1;
    }
  }
  for (int ring = 0; !(best >= 0.0) && ring <= std::max(this->Nx, this->Ny); ++ring)
  {
    for (int j = cj - ring; j <= cj + ring; ++j)
    {
      for (int i = ci - ring; i <= ci + ring; ++i)
      {
        if (i < 0 || j < 0 || i >= this->Nx || j >= this->Ny ||
          (std::abs(i - ci) != ring && std::abs(j - cj) != ring))
        {
          continue;
        }
        const size_t cell = static_cast<size_t>(j) * this->Nx + i;
        const int* list = this->BinTriangles.data();
        scan(list + this->BinStart[cell], list + this->BinStart[cell + 1]);
      }
    }
    if (bestT >= 0 && (best >= 0.0 || ring >= 1))
    {
      break;
    }
  }
  return bestT;
}

namespace
{
/// Laplace's equation on an nx x ny grid (five-point stencil, Neumann at the grid's border) for
/// each column of `value`, its nodes with `fixed` set Dirichlet data, the others solved for.
void SolveLaplace(
  int nx, int ny, const std::vector<char>& fixed, std::vector<std::array<double, 2>>& value)
{
  const int n = nx * ny;
  std::vector<int> unknown(n, -1);
  int nu = 0;
  for (int c = 0; c < n; ++c)
  {
    if (!fixed[c])
    {
      unknown[c] = nu++;
    }
  }
  if (nu == 0)
  {
    return;
  }
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<size_t>(nu) * 5);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nu, 2);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const int c = j * nx + i;
      const int r = unknown[c];
      if (r < 0)
      {
        continue;
      }
      const int nb[4][2] = { { i - 1, j }, { i + 1, j }, { i, j - 1 }, { i, j + 1 } };
      double diag = 0.0;
      for (const auto& q : nb)
      {
        if (q[0] < 0 || q[1] < 0 || q[0] >= nx || q[1] >= ny)
        {
          continue;
        }
        diag += 1.0;
        const int cq = q[1] * nx + q[0];
        if (unknown[cq] >= 0)
        {
          triplets.emplace_back(r, unknown[cq], -1.0);
        }
        else
        {
          rhs(r, 0) += value[cq][0];
          rhs(r, 1) += value[cq][1];
        }
      }
      triplets.emplace_back(r, r, diag);
    }
  }
  Eigen::SparseMatrix<double> a(nu, nu);
  a.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  if (solver.info() != Eigen::Success)
  {
    throw InputError("the Laplacian smoothing of the metric failed");
  }
  const Eigen::MatrixXd x = solver.solve(rhs);
  for (int c = 0; c < n; ++c)
  {
    if (unknown[c] >= 0)
    {
      value[c] = { x(unknown[c], 0), x(unknown[c], 1) };
    }
  }
}
}

GridMetricField::GridMetricField(Vec2 lo, Vec2 hi, const std::vector<Vec2>& points,
  const std::vector<Metric>& metrics, int resolution)
{
  if (points.empty() || points.size() != metrics.size())
  {
    throw InputError("no metric data to spread over the domain");
  }
  const double w = hi.x - lo.x, h = hi.y - lo.y;
  const double d = std::max(w, h) / std::max(4, resolution);
  this->Nx = static_cast<int>(std::ceil(w / d)) + 3;
  this->Ny = static_cast<int>(std::ceil(h / d)) + 3;
  this->Dx = this->Dy = d;
  this->Lo = { lo.x - d, lo.y - d };
  const int n = this->Nx * this->Ny;

  // Smoothed quantities: the direction as a line field (cos 2t, sin 2t) of the long side's angle
  // t, so that opposite directions agree, and the logarithms of the two sizes. Smoothing log M
  // instead would average differently oriented tensors into isotropic ones and lose the anisotropy
  // between boundaries of different directions; the line field keeps it everywhere but at its
  // singular points. Dirichlet data: the average of the data nearest to each grid node; for the
  // direction, of the data with axes only. An isotropic tensor has none (its decomposition's e1 is
  // the x axis or rounding noise), and counted, it pulled the directions of a layer whose aspect
  // ratio fades to 1 towards x across the domain: a layer along a line at 30 degrees, its
  // metric given at the loop points (TestRandomInputs, seed 1), turned by up to 0.45 radians
  // over one cell (aqmMetricTurn.h) where it keeps one direction.
  std::vector<std::array<double, 2>> direction(n, { 0.0, 0.0 }), sizes(n, { 0.0, 0.0 });
  std::vector<int> count(n, 0), withAxes(n, 0);
  for (size_t k = 0; k < points.size(); ++k)
  {
    const int i =
      std::min(this->Nx - 1, std::max(0, int(std::lround((points[k].x - this->Lo.x) / d))));
    const int j =
      std::min(this->Ny - 1, std::max(0, int(std::lround((points[k].y - this->Lo.y) / d))));
    const int c = j * this->Nx + i;
    const Frame f = Decompose(metrics[k]);
    sizes[c][0] += std::log(f.h1);
    sizes[c][1] += std::log(f.h2);
    ++count[c];
    if (!f.Isotropic())
    {
      const double t = std::atan2(f.e1.y, f.e1.x);
      direction[c][0] += std::cos(2.0 * t);
      direction[c][1] += std::sin(2.0 * t);
      ++withAxes[c];
    }
  }
  std::vector<char> fixedSizes(n), fixedDirection(n);
  bool anyAxes = false;
  for (int c = 0; c < n; ++c)
  {
    fixedSizes[c] = count[c] > 0;
    fixedDirection[c] = withAxes[c] > 0;
    anyAxes = anyAxes || withAxes[c] > 0;
    for (int q = 0; q < 2; ++q)
    {
      sizes[c][q] /= std::max(1, count[c]);
      direction[c][q] /= std::max(1, withAxes[c]);
    }
  }
  SolveLaplace(this->Nx, this->Ny, fixedSizes, sizes);
  if (anyAxes)
  {
    SolveLaplace(this->Nx, this->Ny, fixedDirection, direction);
  }
  else
  {
    std::fill(direction.begin(), direction.end(), std::array<double, 2>{ 1.0, 0.0 });
  }
  // Back to tensors (stored as log M for the bilinear interpolation).
  this->LogMetrics.resize(n);
  for (int c = 0; c < n; ++c)
  {
    const double t = 0.5 * std::atan2(direction[c][1], direction[c][0]);
    Frame f;
    f.e1 = { std::cos(t), std::sin(t) };
    f.e2 = { -f.e1.y, f.e1.x };
    f.h1 = std::exp(sizes[c][0]);
    f.h2 = std::exp(sizes[c][1]);
    this->LogMetrics[c] = Log(Compose(f));
  }
}

Metric GridMetricField::At(Vec2 p) const
{
  const double fx = std::min(double(this->Nx - 1), std::max(0.0, (p.x - this->Lo.x) / this->Dx));
  const double fy = std::min(double(this->Ny - 1), std::max(0.0, (p.y - this->Lo.y) / this->Dy));
  const int i = std::min(this->Nx - 2, static_cast<int>(fx));
  const int j = std::min(this->Ny - 2, static_cast<int>(fy));
  const double s = fx - i, t = fy - j;
  const Metric& a = this->LogMetrics[j * this->Nx + i];
  const Metric& b = this->LogMetrics[j * this->Nx + i + 1];
  const Metric& c = this->LogMetrics[(j + 1) * this->Nx + i];
  const Metric& d = this->LogMetrics[(j + 1) * this->Nx + i + 1];
  return Exp(a * ((1 - s) * (1 - t)) + b * (s * (1 - t)) + c * ((1 - s) * t) + d * (s * t));
}
}
