#include "aqmHessianMetric.h"

#include "aqmError.h"

#include <Eigen/Dense>

#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace aqm
{
namespace
{
/// Rings of neighbours a fit may take at most.
constexpr int MaxRings = 6;

/// The eigensystem of |h| (h's eigenvalues made absolute), l1 <= l2, v2 = v1 turned by +90 degrees.
Eigensystem AbsoluteEigen(const Metric& h)
{
  Eigensystem e = SymmetricEigen(h);
  e.l1 = std::fabs(e.l1);
  e.l2 = std::fabs(e.l2);
  if (e.l1 > e.l2)
  {
    std::swap(e.l1, e.l2);
    const Vec2 v1 = e.v1;
    e.v1 = e.v2;
    e.v2 = { -v1.x, -v1.y };
  }
  return e;
}

/// The internal functions read any mesh with members X and Cells as SampledField's: the field
/// itself, or HessianMetric's copy of its points brought to unit size (FieldView); the values
/// come apart (FieldValues).
struct FieldView
{
  std::vector<Vec2> X;
  const std::vector<std::vector<int>>& Cells;
};

/// Each point's neighbours, sorted: the other points of its triangles and quads, and its two
/// neighbours along larger polygons (all their points would make a fit of the whole polygon).
template <class Field>
std::vector<std::vector<int>> Neighbours(const Field& f)
{
  std::vector<std::vector<int>> out(f.X.size());
  for (const auto& cell : f.Cells)
  {
    const size_t n = cell.size();
    for (size_t a = 0; a < n; ++a)
    {
      for (size_t b = 0; b < n; ++b)
      {
        if (a != b && (n <= 4 || b == (a + 1) % n || a == (b + 1) % n))
        {
          out[cell[a]].push_back(cell[b]);
        }
      }
    }
  }
  for (auto& v : out)
  {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  return out;
}

/// Values of several fields at the same points (each a vector over the points).
using FieldValues = std::vector<const std::vector<double>*>;

/// Fits u_j - u_i = g.d + d^T H d / 2 over the points `fit` (d = x_j - x_i) for each field of `u`
/// (one least-squares problem: the same points, a right-hand side per field), writing each
/// field's H to h[k]; false when the points do not determine the five unknowns.
template <class Field>
bool FitQuadratic(const Field& f, int i, const std::vector<int>& fit, const FieldValues& u,
  Metric* h, double& radius)
{
  const Vec2 xi = f.X[i];
  double scale = 0.0;
  for (const int j : fit)
  {
    scale = std::max(scale, Norm(f.X[j] - xi));
  }
  if (!(scale > 0.0))
  {
    return false;
  }
  // Columns in units of the stencil's radius, so that the rank test compares like with like.
  Eigen::MatrixXd a(fit.size(), 5);
  for (size_t k = 0; k < fit.size(); ++k)
  {
    const Vec2 d = (1.0 / scale) * (f.X[fit[k]] - xi);
    a.row(static_cast<Eigen::Index>(k)) << d.x, d.y, 0.5 * d.x * d.x, d.x * d.y, 0.5 * d.y * d.y;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  qr.setThreshold(1e-8);
  if (qr.rank() < 5)
  {
    return false;
  }
  const double s2 = 1.0 / (scale * scale);
  radius = scale;
  bool finite = true;
  Eigen::VectorXd b(fit.size());
  for (size_t c = 0; c < u.size(); ++c)
  {
    // A field at a time, as vectors (a matrix right-hand side takes Eigen's blocked triangular
    // solve, whose rounding differs: single-field metrics stay as they were, bit for bit).
    for (size_t k = 0; k < fit.size(); ++k)
    {
      b[static_cast<Eigen::Index>(k)] = (*u[c])[fit[k]] - (*u[c])[i];
    }
    const Eigen::VectorXd x = qr.solve(b);
    h[c] = { x[2] * s2, x[3] * s2, x[4] * s2 };
    finite = finite && std::isfinite(h[c].xx) && std::isfinite(h[c].xy) && std::isfinite(h[c].yy);
  }
  return finite;
}

/// Calls triangle(a, b, c, area) for every triangle of the cells, each cell fanned from its first
/// point, the area signed by the cell's own orientation (relative to its first point: no
/// cancellation far from the origin).
template <class Field, class Triangle>
void ForEachTriangle(const Field& f, Triangle triangle)
{
  for (const auto& cell : f.Cells)
  {
    const int n = static_cast<int>(cell.size());
    const Vec2 x0 = f.X[cell[0]];
    double signedArea = 0.0;
    for (int k = 1; k + 1 < n; ++k)
    {
      signedArea += Cross(f.X[cell[k]] - x0, f.X[cell[k + 1]] - x0);
    }
    const double orientation = signedArea >= 0.0 ? 1.0 : -1.0;
    for (int k = 1; k + 1 < n; ++k)
    {
      triangle(cell[0], cell[k], cell[k + 1],
        0.5 * orientation * Cross(f.X[cell[k]] - x0, f.X[cell[k + 1]] - x0));
    }
  }
}

/// The integral of a point value interpolated linearly over the cells' triangles.
template <class Field, class Value>
double Integrate(const Field& f, Value value)
{
  double sum = 0.0;
  ForEachTriangle(f,
    [&](int a, int b, int c, double area)
    { sum += area * (value(a) + value(b) + value(c)) / 3.0; });
  return sum;
}

/// The integral over a triangle of area `area` of exp(l), l linear with corner values a[0..2]:
/// Dunavant's 7-point rule (degree 5), on quarters while l spans more than 1.
double IntegrateExp(const double a[3], double area, int depth = 0)
{
  const double lo = std::min({ a[0], a[1], a[2] }), hi = std::max({ a[0], a[1], a[2] });
  if (!(hi > -std::numeric_limits<double>::infinity()))
  {
    return 0.0;
  }
  if (hi - lo <= 0.05)
  {
    // About the mean c, with d_i = a_i - c: the mean of exp(c + d.lambda) over the triangle is
    // exp(c) (1 + sum d_i^2 / 24 + ...) (E[lambda_i lambda_j] = (1 + [i = j]) / 12); the next
    // term is below 1e-5 of it here.
    const double c = (a[0] + a[1] + a[2]) / 3.0;
    const double d0 = a[0] - c, d1 = a[1] - c, d2 = a[2] - c;
    return area * std::exp(c) * (1.0 + (d0 * d0 + d1 * d1 + d2 * d2) / 24.0);
  }
  if (hi - lo > 1.0 && depth < 8)
  {
    const double m01 = 0.5 * (a[0] + a[1]), m12 = 0.5 * (a[1] + a[2]), m20 = 0.5 * (a[2] + a[0]);
    const double t[4][3] = { { a[0], m01, m20 }, { m01, a[1], m12 }, { m20, m12, a[2] },
      { m12, m20, m01 } };
    double sum = 0.0;
    for (const auto& q : t)
    {
      sum += IntegrateExp(q, 0.25 * area, depth + 1);
    }
    return sum;
  }
  struct Point
  {
    double W, L[3];
  };
  static const Point rule[7] = { { 0.225, { 1.0 / 3, 1.0 / 3, 1.0 / 3 } },
    { 0.132394152788506, { 0.059715871789770, 0.470142064105115, 0.470142064105115 } },
    { 0.132394152788506, { 0.470142064105115, 0.059715871789770, 0.470142064105115 } },
    { 0.132394152788506, { 0.470142064105115, 0.470142064105115, 0.059715871789770 } },
    { 0.125939180544827, { 0.797426985353087, 0.101286507323456, 0.101286507323456 } },
    { 0.125939180544827, { 0.101286507323456, 0.797426985353087, 0.101286507323456 } },
    { 0.125939180544827, { 0.101286507323456, 0.101286507323456, 0.797426985353087 } } };
  double sum = 0.0;
  for (const Point& q : rule)
  {
    sum += q.W * std::exp(q.L[0] * a[0] + q.L[1] * a[1] + q.L[2] * a[2]);
  }
  return area * sum;
}

/// For an increasing f (log C - log N against log D), an x with |f(x)| <= tolerance: secant steps
/// from x0 (the first with slope 1, the identity's; slopes kept within [0.05, 1], as bounds on the
/// sizes flatten f) until f changes sign (at most 40), then regula falsi (Illinois) on the
/// bracket (at most 100 steps); where the steps find no sign change (f flattened further), on the
/// bracket of [xmin, xmax] (f(xmin) = ymin < 0 < ymax = f(xmax), known beforehand) and the last
/// step. Returns the last x evaluated, y = f(x); `converged` whether |y| <= tolerance.
template <class F>
double SolveIncreasing(F f, double x0, double tolerance, double xmin, double ymin, double xmax,
  double ymax, double& y, bool& converged)
{
  double x = x0;
  y = f(x);
  double xa = x, ya = y;
  double slope = 1.0;
  for (int it = 0; it < 40 && std::fabs(y) > tolerance && (y > 0.0) == (ya > 0.0); ++it)
  {
    if (it > 0 && x != xa)
    {
      slope = std::clamp((y - ya) / (x - xa), 0.05, 1.0);
    }
    xa = x;
    ya = y;
    x -= y / slope;
    y = f(x);
  }
  // The bracket: (xa, ya) and (x, y) on either side of 0, or, if the steps ran out, the last
  // step and the known end on the other side.
  double xlo = ya < 0.0 ? xa : x, ylo = ya < 0.0 ? ya : y;
  double xhi = ya < 0.0 ? x : xa, yhi = ya < 0.0 ? y : ya;
  if ((y > 0.0) == (ya > 0.0))
  {
    if (y > 0.0)
    {
      xhi = x;
      yhi = y;
      xlo = xmin;
      ylo = ymin;
    }
    else
    {
      xlo = x;
      ylo = y;
      xhi = xmax;
      yhi = ymax;
    }
  }
  int side = 0;
  for (int it = 0; it < 100 && std::fabs(y) > tolerance && ylo < 0.0 && yhi > 0.0; ++it)
  {
    x = (xlo * yhi - xhi * ylo) / (yhi - ylo);
    y = f(x);
    if (y > 0.0)
    {
      xhi = x;
      yhi = y;
      ylo *= side == 1 ? 0.5 : 1.0;
      side = 1;
    }
    else
    {
      xlo = x;
      ylo = y;
      yhi *= side == -1 ? 0.5 : 1.0;
      side = -1;
    }
  }
  converged = std::fabs(y) <= tolerance;
  return x;
}

/// How messages name field k (0: U, then Others): its label, or its place.
std::string FieldName(const SampledField& f, size_t k)
{
  return k < f.Labels.size() && !f.Labels[k].empty() ? "the field '" + f.Labels[k] + "'"
                                                     : "field " + std::to_string(k + 1);
}

void CheckField(const SampledField& f)
{
  if (f.X.size() != f.U.size())
  {
    throw InputError("the field has " + std::to_string(f.U.size()) + " values for " +
      std::to_string(f.X.size()) + " points");
  }
  for (size_t k = 0; k < f.Others.size(); ++k)
  {
    if (f.Others[k].size() != f.X.size())
    {
      throw InputError(FieldName(f, k + 1) + " has " + std::to_string(f.Others[k].size()) +
        " values for " + std::to_string(f.X.size()) + " points");
    }
  }
  for (size_t i = 0; i < f.X.size(); ++i)
  {
    if (!std::isfinite(f.X[i].x) || !std::isfinite(f.X[i].y))
    {
      throw InputError("point " + std::to_string(i) + " has a coordinate that is not finite");
    }
    if (!std::isfinite(f.U[i]))
    {
      throw InputError(f.Others.empty() && f.Labels.empty()
          ? "the field's value at point " + std::to_string(i) + " is not finite"
          : "the value of " + FieldName(f, 0) + " at point " + std::to_string(i) +
            " is not finite");
    }
    for (size_t k = 0; k < f.Others.size(); ++k)
    {
      if (!std::isfinite(f.Others[k][i]))
      {
        throw InputError("the value of " + FieldName(f, k + 1) + " at point " + std::to_string(i) +
          " is not finite");
      }
    }
  }
  if (f.Cells.empty())
  {
    throw InputError("no 2D cells: the Hessian needs the mesh the field is sampled on");
  }
  for (size_t c = 0; c < f.Cells.size(); ++c)
  {
    if (f.Cells[c].size() < 3)
    {
      throw InputError("cell " + std::to_string(c) + " of the field has fewer than three points");
    }
    for (const int p : f.Cells[c])
    {
      if (p < 0 || p >= static_cast<int>(f.X.size()))
      {
        throw InputError(
          "cell " + std::to_string(c) + " of the field names a point that does not exist");
      }
    }
  }
}
}

namespace
{
/// Per field of `u` and per point, the Hessian (zero at points in no cell: they carry no area);
/// throws where the neighbours of a point in a cell do not determine a quadratic. `wide`: points
/// whose fit took more than two rings; `unused`: points in no cell.
template <class Field>
std::vector<std::vector<Metric>> Recover(const Field& f, const FieldValues& u,
  const HessianMetricOptions& options, int& wide, int& unused, std::vector<double>* radii = nullptr)
{
  const int n = static_cast<int>(f.X.size());
  const size_t minPoints = static_cast<size_t>(std::max(5, options.MinFitPoints));
  const std::vector<std::vector<int>> neighbours = Neighbours(f);
  std::vector<std::vector<Metric>> h(u.size(), std::vector<Metric>(n, Metric{ 0.0, 0.0, 0.0 }));
  std::vector<int> rings(n, 0);
  std::vector<double> radius(n, 0.0);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      std::vector<int> fit, front, next;
      std::vector<int> seen; // sorted
      std::vector<Metric> hi(u.size());
      for (vtkIdType id = begin; id < end; ++id)
      {
        const int i = static_cast<int>(id);
        if (neighbours[i].empty())
        {
          continue;
        }
        fit.clear();
        seen.assign(1, i);
        front.assign(1, i);
        int ring = 0;
        bool done = false;
        while (!done && ring < MaxRings && !front.empty())
        {
          // The next ring: the neighbours of the last one not taken yet.
          next.clear();
          for (const int p : front)
          {
            for (const int q : neighbours[p])
            {
              const auto at = std::lower_bound(seen.begin(), seen.end(), q);
              if (at == seen.end() || *at != q)
              {
                seen.insert(at, q);
                next.push_back(q);
              }
            }
          }
          ++ring;
          fit.insert(fit.end(), next.begin(), next.end());
          front.swap(next);
          done = fit.size() >= minPoints && FitQuadratic(f, i, fit, u, hi.data(), radius[i]);
        }
        rings[i] = done ? ring : -1;
        for (size_t k = 0; done && k < u.size(); ++k)
        {
          h[k][i] = hi[k];
        }
      }
    });
  wide = 0;
  unused = 0;
  for (int i = 0; i < n; ++i)
  {
    if (rings[i] < 0)
    {
      throw InputError("the neighbours of point " + std::to_string(i) +
        " do not determine a quadratic (fewer than 5 of them within " + std::to_string(MaxRings) +
        " rings, or all on one line or conic): the solution's mesh is too coarse there");
    }
    wide += rings[i] > 2 ? 1 : 0;
    unused += neighbours[i].empty() ? 1 : 0;
  }
  if (radii)
  {
    radii->swap(radius);
  }
  return h;
}

/// The cells' edges as adjacency lists (each edge once in each end's list).
struct EdgeGraph
{
  std::vector<int> Start; ///< point i's neighbours: Neighbour[Start[i] .. Start[i + 1])
  std::vector<int> Neighbour;
  size_t Edges = 0;
};

template <class Field>
EdgeGraph CellEdges(const Field& f)
{
  std::vector<std::pair<int, int>> edges;
  for (const auto& cell : f.Cells)
  {
    for (size_t k = 0; k < cell.size(); ++k)
    {
      const int a = cell[k], b = cell[(k + 1) % cell.size()];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  const int n = static_cast<int>(f.X.size());
  EdgeGraph g;
  g.Edges = edges.size();
  g.Start.assign(n + 1, 0);
  for (const auto& [a, b] : edges)
  {
    ++g.Start[a + 1];
    ++g.Start[b + 1];
  }
  for (int v = 0; v < n; ++v)
  {
    g.Start[v + 1] += g.Start[v];
  }
  std::vector<int> fill(g.Start.begin(), g.Start.end() - 1);
  g.Neighbour.resize(g.Start[n]);
  for (const auto& [a, b] : edges)
  {
    g.Neighbour[fill[a]++] = b;
    g.Neighbour[fill[b]++] = a;
  }
  return g;
}

/// The gradation over the edges of `graph` (CellEdges of f).
template <class Field>
int Grade(const Field& f, const EdgeGraph& graph, double beta, std::vector<Metric>& m)
{
  const int n = static_cast<int>(m.size());
  const std::vector<int>& start = graph.Start;
  const std::vector<int>& neighbour = graph.Neighbour;
  const double logBeta = std::log(beta);
  std::vector<char> refined(m.size(), 0);
  // From i to j: M_j intersected with M_i grown along the edge; true when M_j changed.
  auto relax = [&](int i, int j)
  {
    const double l = m[i].Length(f.X[j] - f.X[i]);
    const double eta = 1.0 / ((1.0 + l * logBeta) * (1.0 + l * logBeta));
    const Metric grown = m[i] * eta;
    // Most edges: M_j already holds the grown M_i (their difference is negative semi-definite).
    const Metric d{ grown.xx - m[j].xx, grown.xy - m[j].xy, grown.yy - m[j].yy };
    if (d.xx <= 0.0 && d.yy <= 0.0 && d.Det() >= 0.0)
    {
      return false;
    }
    const Metric g = Intersect(m[j], grown);
    const double scale = std::fabs(m[j].xx) + std::fabs(m[j].yy);
    if (!g.IsSPD() ||
      std::fabs(g.xx - m[j].xx) + std::fabs(g.xy - m[j].xy) + std::fabs(g.yy - m[j].yy) <=
        1e-6 * scale)
    {
      // (Not definite: the intersection's rounding at aspect ratios near 1e6; M_j stays.)
      return false;
    }
    m[j] = g;
    refined[j] = 1;
    return true;
  };
  // A queue of the points whose metric changed (all at first, in order), each relaxing its
  // neighbours, until none changes or 200 relaxations per edge have been made.
  std::vector<int> queue(n);
  std::vector<char> queued(n, 1);
  for (int v = 0; v < n; ++v)
  {
    queue[v] = v;
  }
  size_t head = 0, budget = 200 * graph.Edges;
  while (head < queue.size() && budget > 0)
  {
    const int i = queue[head++];
    queued[i] = 0;
    for (int k = start[i]; k < start[i + 1] && budget > 0; ++k, --budget)
    {
      const int j = neighbour[k];
      if (relax(i, j) && !queued[j])
      {
        queued[j] = 1;
        queue.push_back(j);
      }
    }
    if (head > 4 * static_cast<size_t>(n) && head * 2 > queue.size())
    {
      // Compact the queue's consumed front.
      queue.erase(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(head));
      head = 0;
    }
  }
  return static_cast<int>(std::count(refined.begin(), refined.end(), 1));
}

template <class Field>
double Complexity(const Field& f, const std::vector<Metric>& m)
{
  // log sqrt(det M) is linear where log M is: the meshers interpolate log-Euclidean.
  double sum = 0.0;
  ForEachTriangle(f,
    [&](int a, int b, int c, double area)
    {
      double l[3];
      const int corner[3] = { a, b, c };
      for (int k = 0; k < 3; ++k)
      {
        const double det = m[corner[k]].Det();
        l[k] = det > 0.0 ? 0.5 * std::log(det) : -std::numeric_limits<double>::infinity();
      }
      sum += IntegrateExp(l, area);
    });
  return sum;
}

std::string Number(double v)
{
  std::ostringstream o;
  o << v;
  return o.str();
}
}

std::vector<Metric> RecoverHessian(
  const SampledField& f, const HessianMetricOptions& options, HessianMetricReport* report)
{
  CheckField(f);
  int wide = 0, unused = 0;
  std::vector<Metric> h = std::move(Recover(f, { &f.U }, options, wide, unused)[0]);
  if (report)
  {
    report->WideFits = wide;
    report->UnusedPoints = unused;
  }
  return h;
}

Metric Intersect(const Metric& a, const Metric& b)
{
  // In the frame where a is the identity (a^(1/2) c a^(1/2) = b), the larger of 1 and c's
  // eigenvalues along c's eigenvectors.
  const Eigensystem ea = SymmetricEigen(a);
  const double r1 = std::sqrt(ea.l1), r2 = std::sqrt(ea.l2);
  const Metric half = FromEigen(r1, ea.v1, r2, ea.v2);
  const Metric halfInverse = FromEigen(1.0 / r1, ea.v1, 1.0 / r2, ea.v2);
  auto product = [](const Metric& p, const Metric& q, const Metric& r)
  {
    const Eigen::Matrix2d mp{ { p.xx, p.xy }, { p.xy, p.yy } };
    const Eigen::Matrix2d mq{ { q.xx, q.xy }, { q.xy, q.yy } };
    const Eigen::Matrix2d mr{ { r.xx, r.xy }, { r.xy, r.yy } };
    const Eigen::Matrix2d t = mp * mq * mr;
    return Metric{ t(0, 0), 0.5 * (t(0, 1) + t(1, 0)), t(1, 1) };
  };
  const Eigensystem ec = SymmetricEigen(product(halfInverse, b, halfInverse));
  return product(half, FromEigen(std::max(1.0, ec.l1), ec.v1, std::max(1.0, ec.l2), ec.v2), half);
}

int GradeMetric(const SampledField& f, double beta, std::vector<Metric>& m)
{
  CheckField(f);
  if (m.size() != f.X.size())
  {
    throw InputError("the gradation needs one metric per point");
  }
  return Grade(f, CellEdges(f), beta, m);
}

double MetricComplexity(const SampledField& f, const std::vector<Metric>& m)
{
  return Complexity(f, m);
}

std::vector<Metric> HessianMetric(const SampledField& f, const HessianMetricOptions& options,
  HessianMetricReport& report, std::vector<Metric>* hessian)
{
  report = HessianMetricReport();
  auto progress = [&](const char* stage, double fraction)
  {
    if (options.Progress && !options.Progress(stage, fraction))
    {
      throw Aborted();
    }
  };
  CheckField(f);
  if (!(options.TargetElements >= 1.0) || !std::isfinite(options.TargetElements))
  {
    throw InputError("the number of elements asked must be at least 1");
  }
  if (!(options.Norm == 0.0 || options.Norm >= 1.0) || !std::isfinite(options.Norm))
  {
    throw InputError("the error norm p must be at least 1 (or 0 for infinity)");
  }
  if (!(options.MaxAspectRatio >= 1.0 && options.MaxAspectRatio <= 1e6))
  {
    throw InputError("the largest aspect ratio must be in [1, 1e6]");
  }
  // Points and values brought to unit size: the bounding box's centre at the origin and its
  // diagonal 1, each field's range 1 (metrics of sizes 1e-100 or 1e100 stay within double's range;
  // the metric is M' / diagonal^2, the Hessian H' range / diagonal^2).
  FieldValues fields{ &f.U };
  for (const std::vector<double>& other : f.Others)
  {
    fields.push_back(&other);
  }
  report.Fields = static_cast<int>(fields.size());
  Vec2 lo = f.X[0], hi = f.X[0];
  for (const Vec2& x : f.X)
  {
    lo = { std::min(lo.x, x.x), std::min(lo.y, x.y) };
    hi = { std::max(hi.x, x.x), std::max(hi.y, x.y) };
  }
  const double diagonal = Norm(hi - lo);
  if (!(diagonal > 0.0) || !std::isfinite(diagonal))
  {
    throw InputError("the field's points span no finite extent");
  }
  const Vec2 centre = 0.5 * (lo + hi);
  FieldView g{ std::vector<Vec2>(f.X.size()), f.Cells };
  for (size_t i = 0; i < f.X.size(); ++i)
  {
    g.X[i] = (1.0 / diagonal) * (f.X[i] - centre);
  }
  const double area = Integrate(g, [](int) { return 1.0; });
  report.Area = area * diagonal * diagonal;
  if (!(area > 0.0))
  {
    throw InputError("the cells have no area");
  }
  report.MinSize = options.MinSize > 0.0 ? options.MinSize : 1e-5 * diagonal;
  report.MaxSize = options.MaxSize > 0.0 ? options.MaxSize : 0.25 * diagonal;
  if (!(report.MinSize <= report.MaxSize) || !std::isfinite(report.MaxSize))
  {
    throw InputError("the smallest size (" + Number(report.MinSize) + ") exceeds the largest (" +
      Number(report.MaxSize) + ")");
  }

  // Each field's Hessian, as |H| (eigenvalues made absolute, l1 <= l2 with v2 = v1 turned by +90
  // degrees) in its unit range, and whether it is curved.
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const int n = static_cast<int>(f.X.size());
  std::vector<double> radius;
  std::vector<std::vector<Eigensystem>> curvedFields;
  std::vector<Eigensystem> s; // the metric's |H| per point (the first field's if none is curved)
  // Each field's range and largest magnitude, and the largest magnitude of each array's fields.
  std::vector<double> umins(fields.size()), umaxs(fields.size()), ubigs(fields.size());
  std::vector<double> arrayBig(fields.size(), 0.0);
  auto resolution = [&](size_t k)
  {
    return k < f.Resolution.size() && f.Resolution[k] > 0.0
      ? f.Resolution[k]
      : std::numeric_limits<double>::epsilon();
  };
  auto arrayOf = [&](size_t k)
  { return k < f.Array.size() ? f.Array[k] : -1 - static_cast<int>(k); };
  for (size_t k = 0; k < fields.size(); ++k)
  {
    const std::vector<double>& u = *fields[k];
    umins[k] = umaxs[k] = u[0];
    ubigs[k] = 0.0;
    for (const double v : u)
    {
      umins[k] = std::min(umins[k], v);
      umaxs[k] = std::max(umaxs[k], v);
      ubigs[k] = std::max(ubigs[k], std::fabs(v));
    }
    if (!std::isfinite(umaxs[k] - umins[k]))
    {
      throw InputError("the values of " + FieldName(f, k) + " span no finite range");
    }
  }
  for (size_t k = 0; k < fields.size(); ++k)
  {
    for (size_t j = 0; j < fields.size(); ++j)
    {
      arrayBig[k] = std::max(arrayBig[k], arrayOf(j) == arrayOf(k) ? ubigs[j] : 0.0);
    }
  }
  // The fields ranged to 1, all fitted at once (the same least-squares problem at each point, a
  // right-hand side per field): the first always (its fits also give each point's fit radius,
  // and the Hessian asked for), the others unless constant.
  std::vector<char> constant(fields.size());
  std::vector<std::vector<double>> ranged;
  std::vector<size_t> fitted; // the fields fitted, in order
  for (size_t k = 0; k < fields.size(); ++k)
  {
    const std::vector<double>& u = *fields[k];
    const double umin = umins[k], umax = umaxs[k], ubig = ubigs[k];
    const double range = umax - umin;
    // Constant: values that vary by at most 1,000 units of their rounding (Resolution: 2.2e-13
    // of their magnitude in double precision, 1.2e-4 in single), about a constant (a pressure's
    // 1 + 1e-13 rand) or about 0 against the largest magnitude of their array's fields (a 2D
    // velocity's z component): left out, with no warning. (Ranged to 1, such noise has a Hessian
    // as large as any field's. At 1e-8 of the magnitude, the first rule took the front plus 1e9,
    // seven digits of signal, for a constant.)
    const double unit = 1e3 * resolution(k);
    constant[k] = !(range > unit * ubig) || !(range > unit * arrayBig[k]);
    report.ConstantFields += constant[k] ? 1 : 0;
    if (constant[k] && k > 0)
    {
      continue;
    }
    std::vector<double>& r = ranged.emplace_back(u.size());
    for (size_t i = 0; i < u.size(); ++i)
    {
      r[i] = range > 0.0 ? (u[i] - 0.5 * (umin + umax)) / range : 0.0;
    }
    fitted.push_back(k);
  }
  FieldValues values;
  for (const std::vector<double>& r : ranged)
  {
    values.push_back(&r);
  }
  progress("Fitting the solution's Hessians", 0.05);
  const std::vector<std::vector<Metric>> hessians =
    Recover(g, values, options, report.WideFits, report.UnusedPoints, &radius);
  for (size_t j = 0; j < fitted.size(); ++j)
  {
    const size_t k = fitted[j];
    const std::vector<Metric>& h = hessians[j];
    const double range = umaxs[k] - umins[k], ubig = ubigs[k];
    if (hessian && k == 0)
    {
      hessian->resize(h.size());
      const double toWorld = range / (diagonal * diagonal);
      for (size_t i = 0; i < h.size(); ++i)
      {
        (*hessian)[i] = h[i] * toWorld;
      }
    }
    std::vector<Eigensystem> e(n);
    for (int i = 0; i < n; ++i)
    {
      e[i] = AbsoluteEigen(h[i]);
    }
    // In unit sizes the quadratic part's variation over the domain is about the largest
    // eigenvalue, the field's own 1. Where it is below 1e-9 at every point, or below what the
    // values' rounding makes of each point's fit (their offset from 0 costs digits: an error of
    // about eps max|u| / range over the fit's radius squared), it is rounding: a linear field.
    const double digits = range > 0.0 ? resolution(k) * ubig / range : 0.0;
    bool curved = false;
    for (int i = 0; i < n && !curved && !constant[k]; ++i)
    {
      const double noise = radius[i] > 0.0 ? 100.0 * digits / (radius[i] * radius[i]) : 0.0;
      curved = e[i].l2 > std::max(1e-9, noise);
    }
    report.LinearFields += !curved && !constant[k] ? 1 : 0;
    if (curved)
    {
      curvedFields.push_back(std::move(e));
    }
    else if (k == 0)
    {
      s = std::move(e); // kept if no field is curved (the metric is then uniform)
    }
  }
  report.ZeroHessian = curvedFields.empty();
  if (curvedFields.size() == 1)
  {
    s = std::move(curvedFields[0]);
  }
  else if (curvedFields.size() > 1)
  {
    progress("Intersecting the fields' Hessians", 0.35);
    s.resize(n);
    // The curved fields' |H| intersected pairwise (Intersect), at each point in an order of their
    // values alone (determinant, largest first, then entries), never of the fields' order, so
    // that the fields' order changes nothing (before, two orders of three fields were 39% apart,
    // and 2% where mirror-image fields' determinants tie and the fields' order broke the tie).
    // Pairwise intersection is not associative, and an order by determinant jumps where two
    // cross: up to four fields are intersected in every order (the first two taken once, as
    // Intersect is symmetric to rounding) and the results averaged, which keeps the metric
    // continuous; five or more in that order. Every result, and so their mean, is at least each
    // field's |H| in every direction. Each eigenvalue is floored at the largest there over the
    // aspect ratio's bound to the fourth (but at least 1e-12 of it, and 1e-12 of the largest
    // anywhere) so that each |H| has an inverse: below the bound's floor (the largest over its
    // square), which lifts it.
    double top = 0.0;
    for (const auto& e : curvedFields)
    {
      for (const Eigensystem& x : e)
      {
        top = std::max(top, x.l2);
      }
    }
    const double a4 = std::pow(options.MaxAspectRatio, 4.0);
    const size_t count = curvedFields.size();
    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        std::vector<std::array<double, 4>> mk(count); // -det, xx, xy, yy
        std::vector<size_t> order(count);
        for (vtkIdType i = begin; i < end; ++i)
        {
          double here = 0.0;
          for (const auto& e : curvedFields)
          {
            here = std::max(here, e[i].l2);
          }
          const double floor = std::max(here * std::max(1.0 / a4, 1e-12), 1e-12 * top);
          for (size_t k = 0; k < count; ++k)
          {
            const Eigensystem& e = curvedFields[k][i];
            const double l1 = std::max(floor, e.l1), l2 = std::max(floor, e.l2);
            const Metric m = FromEigen(l1, e.v1, l2, e.v2);
            mk[k] = { -l1 * l2, m.xx, m.xy, m.yy };
          }
          std::sort(mk.begin(), mk.end());
          auto chain = [&]()
          {
            Metric m{ mk[order[0]][1], mk[order[0]][2], mk[order[0]][3] };
            for (size_t j = 1; j < count; ++j)
            {
              m = Intersect(m, Metric{ mk[order[j]][1], mk[order[j]][2], mk[order[j]][3] });
            }
            return m;
          };
          for (size_t k = 0; k < count; ++k)
          {
            order[k] = k;
          }
          Metric m{ 0.0, 0.0, 0.0 };
          if (count <= 4)
          {
            int orders = 0;
            do
            {
              if (order[0] < order[1])
              {
                m = m + chain();
                ++orders;
              }
            } while (std::next_permutation(order.begin(), order.end()));
            m = m * (1.0 / orders);
          }
          else
          {
            m = chain();
          }
          s[i] = AbsoluteEigen(m);
        }
      });
  }
  const auto t1 = Clock::now();
  report.RecoverySeconds = std::chrono::duration<double>(t1 - t0).count();
  double largest = 0.0;
  for (int i = 0; i < n; ++i)
  {
    largest = std::max(largest, s[i].l2);
  }
  const double tiny = 1e-12 * largest;
  const double a2 = options.MaxAspectRatio * options.MaxAspectRatio;
  int aspect = 0;
  for (int i = 0; i < n; ++i)
  {
    double &l1 = s[i].l1, &l2 = s[i].l2;
    if (report.ZeroHessian)
    {
      l1 = l2 = 1.0;
      continue;
    }
    l2 = std::max(l2, tiny);
    if (l1 < l2 / a2)
    {
      l1 = l2 / a2;
      aspect += radius[i] > 0.0 ? 1 : 0;
    }
    // The L^p scaling; p = infinity leaves |H| as it is.
    if (options.Norm > 0.0)
    {
      const double factor = std::pow(l1 * l2, -1.0 / (2.0 * options.Norm + 2.0));
      l1 *= factor;
      l2 *= factor;
    }
  }
  report.ClampedAspect = aspect;

  // The metric D s_i bounded by the sizes (in unit sizes), then graded and bounded again (an
  // intersection may shorten a size below the smallest, by up to 1 / sqrt(2), or stretch the
  // aspect ratio); its complexity grows with D.
  const double lmin = diagonal * diagonal / (report.MaxSize * report.MaxSize);
  const double lmax = diagonal * diagonal / (report.MinSize * report.MinSize);
  const bool grade = options.Gradation > 1.0;
  const EdgeGraph graph = grade ? CellEdges(g) : EdgeGraph();
  std::vector<Metric> m(n);
  auto build = [&](double d, bool graded)
  {
    for (int i = 0; i < n; ++i)
    {
      m[i] = FromEigen(std::min(lmax, std::max(lmin, d * s[i].l1)), s[i].v1,
        std::min(lmax, std::max(lmin, d * s[i].l2)), s[i].v2);
    }
    if (graded)
    {
      // Each gradation the costliest step of the search for D: half the rest each time.
      progress("Grading the metric's sizes", 0.9 - 0.4 * std::pow(0.5, report.GradationSteps));
      report.GradedPoints = Grade(g, graph, options.Gradation, m);
      ++report.GradationSteps;
      for (int i = 0; i < n; ++i)
      {
        const Eigensystem e = SymmetricEigen(m[i]);
        const double l2 = std::min(lmax, std::max(lmin, e.l2));
        m[i] = FromEigen(std::min(lmax, std::max({ lmin, e.l1, l2 / a2 })), e.v1, l2, e.v2);
      }
    }
    return Complexity(g, m);
  };
  progress("Scaling the metric to the elements asked", 0.45);
  const double target = options.TargetElements;
  const double fewest = area * lmin, most = area * lmax;
  double complexity = 0.0;
  if (target <= fewest || target >= most)
  {
    complexity = build(target <= fewest ? 0.0 : std::numeric_limits<double>::max(), grade);
    report.TargetReached = false;
  }
  else
  {
    // D in log D, from the unbounded metric's: first without the gradation (to 1e-6), then with
    // it (to 1e-4; it only refines, so D is then smaller), a gradation per step. `m` is always the
    // last step's metric.
    const double d0 = target / Integrate(g, [&](int i) { return std::sqrt(s[i].l1 * s[i].l2); });
    // Every size at the largest below xmin, at the smallest above xmax (graded or not).
    double smallest = std::numeric_limits<double>::infinity(), biggest = 0.0;
    for (int i = 0; i < n; ++i)
    {
      smallest = std::min(smallest, s[i].l1);
      biggest = std::max(biggest, s[i].l2);
    }
    const double xmin = std::log(lmin / biggest) - 1.0, ymin = std::log(fewest / target);
    const double xmax = std::log(lmax / smallest) + 1.0, ymax = std::log(most / target);
    double y = 0.0;
    bool converged = false;
    double x =
      SolveIncreasing([&](double t) { return std::log(build(std::exp(t), false) / target); },
        std::log(d0), 1e-6, xmin, ymin, xmax, ymax, y, converged);
    if (grade)
    {
      x = SolveIncreasing([&](double t) { return std::log(build(std::exp(t), true) / target); }, x,
        1e-4, xmin, ymin, xmax, ymax, y, converged);
    }
    complexity = target * std::exp(y);
    report.TargetReached = converged;
    report.SearchConverged = converged;
  }
  report.Complexity = complexity;
  report.MetricSeconds = std::chrono::duration<double>(Clock::now() - t1).count();
  for (int i = 0; i < n; ++i)
  {
    const Eigensystem e = SymmetricEigen(m[i]);
    const bool used = radius[i] > 0.0;
    report.ClampedMaxSize += used && e.l1 <= lmin * (1.0 + 1e-9) ? 1 : 0;
    report.ClampedMinSize += used && e.l2 >= lmax * (1.0 - 1e-9) ? 1 : 0;
    // Back to the input's units (IsSPD is scale-free: at sizes of 1e100 the determinant
    // underflows where the entries do not).
    m[i] = m[i] * (1.0 / (diagonal * diagonal));
    if (!m[i].IsSPD())
    {
      throw InputError("the metric at point " + std::to_string(i) +
        " is not positive definite and finite (sizes beyond the range of doubles?)");
    }
  }
  if (!std::isfinite(complexity))
  {
    throw InputError("the metric's complexity is not finite");
  }
  return m;
}
}
