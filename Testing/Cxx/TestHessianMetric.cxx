// The metric from a solution's Hessian (aqmHessianMetric.h, vtkHessianMetric):
//  - the recovery is exact for quadratic fields at every point, boundary and corners included, on
//    jittered triangles and on quads, and converges on a smooth field as the mesh is refined;
//  - the metric has the shape the L^p formula gives (aspect ratio sqrt of the eigenvalues' ratio,
//    long side where the second derivative is smallest, in absolute value; its grading with p),
//    the complexity asked, near a bound too, and holds its bounds (aspect ratio, sizes; the
//    target not reached is said);
//  - a linear field gives the uniform metric, with a warning, offset by 1e8 too;
//  - scaled by 1e-100 or 1e100, the same metric in its units; a point in no cell is passed over;
//  - the intersection of metrics holds both, and the gradation grades every edge, refining only;
//  - bad input gives an error naming it and an empty output;
//  - several fields: a field given twice (scaled) or a linear one changes nothing, two crossing
//    fronts get the complexity asked and each front's own shape away from the crossing, two
//    arrays or one of two components the same metric, none named the active scalars', and the
//    mesh of both interpolates each front better than the mesh adapted to the other;
//  - the bundled front (a coarse triangle mesh), through vtkHessianMetric and
//    vtkAnisotropicQuadMesher: a valid mesh of about the elements asked, long and thin along the
//    front, the mesher's metric area the complexity asked, its interpolation error of the front
//    less than half a uniform mesh's of as many quads; the mesher's output (an unstructured
//    grid) meshed again from its Hessian; a 3D cell refused; offset by 1e9, the same metric.
#include "aqmBundledCases.h"
#include "aqmTest.h"

#include "aqmError.h"
#include "aqmHessianMetric.h"
#include "vtkAnisotropicQuadMesher.h"
#include "vtkHessianMetric.h"

#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace
{
using aqm::Vec2;

/// An n x n grid of [x0, x1]^2, interior points jittered by up to `jitter` of a step, as
/// triangles (diagonals alternating) or quads.
aqm::SampledField Grid(int n, double x0, double x1, double jitter, bool quads,
  const std::function<double(Vec2)>& u, uint64_t seed = 1)
{
  aqmtest::Random random(seed);
  aqm::SampledField f;
  const double step = (x1 - x0) / (n - 1);
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      Vec2 x{ x0 + i * step, x0 + j * step };
      if (i > 0 && j > 0 && i + 1 < n && j + 1 < n)
      {
        x = x +
          Vec2{ random.Uniform(-jitter, jitter) * step, random.Uniform(-jitter, jitter) * step };
      }
      f.X.push_back(x);
      f.U.push_back(u(x));
    }
  }
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const int a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      if (quads)
      {
        f.Cells.push_back({ a, b, c, d });
      }
      else if ((i + j) % 2 == 0)
      {
        f.Cells.push_back({ a, b, c });
        f.Cells.push_back({ a, c, d });
      }
      else
      {
        f.Cells.push_back({ a, b, d });
        f.Cells.push_back({ b, c, d });
      }
    }
  }
  return f;
}

/// The bundled front's law.
double FrontLaw(Vec2 x)
{
  return aqmcases::FrontLaw(x.x, x.y);
}

double Difference(const aqm::Metric& a, const aqm::Metric& b)
{
  return std::max({ std::fabs(a.xx - b.xx), std::fabs(a.xy - b.xy), std::fabs(a.yy - b.yy) });
}

/// The largest Difference of two metrics at the same points, relative to the first one's trace.
double RelativeDifference(const std::vector<aqm::Metric>& a, const std::vector<aqm::Metric>& b)
{
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    worst = std::max(worst, Difference(a[i], b[i]) / (a[i].xx + a[i].yy));
  }
  return worst;
}

template <class F>
std::string ErrorOf(F f)
{
  try
  {
    f();
  }
  catch (const aqm::InputError& e)
  {
    return e.what();
  }
  return "";
}

void Exactness()
{
  // u = 2 x^2 - 3 x y + y^2 / 2 + x - y + 4: H = [[4, -3], [-3, 1]].
  auto u = [](Vec2 x) { return 2 * x.x * x.x - 3 * x.x * x.y + 0.5 * x.y * x.y + x.x - x.y + 4; };
  const aqm::Metric exact{ 4.0, -3.0, 1.0 };
  for (const bool quads : { false, true })
  {
    const aqm::SampledField f = Grid(12, -1.0, 2.0, 0.3, quads, u);
    const std::vector<aqm::Metric> h = aqm::RecoverHessian(f, {});
    double worst = 0.0;
    for (const aqm::Metric& m : h)
    {
      worst = std::max(worst, Difference(m, exact));
    }
    std::cout << (quads ? "quads" : "triangles") << ": quadratic field, largest error " << worst
              << "\n";
    AQM_CHECK(worst < 1e-8,
      "a quadratic's Hessian is recovered exactly at every point ("
        << (quads ? "quads" : "triangles") << "), error " << worst);
  }
}

void Convergence()
{
  auto u = [](Vec2 x) { return std::sin(2 * x.x) * std::cos(3 * x.y); };
  auto exact = [](Vec2 x)
  {
    const double s = std::sin(2 * x.x), c = std::cos(3 * x.y);
    return aqm::Metric{ -4 * s * c, -6 * std::cos(2 * x.x) * std::sin(3 * x.y), -9 * s * c };
  };
  double error[2][2] = {}; // [mesh][all, interior]
  for (int k = 0; k < 2; ++k)
  {
    const int n = k == 0 ? 17 : 33;
    const aqm::SampledField f = Grid(n, 0.0, 1.0, 0.2, false, u, 7);
    const std::vector<aqm::Metric> h = aqm::RecoverHessian(f, {});
    for (size_t i = 0; i < h.size(); ++i)
    {
      const Vec2 x = f.X[i];
      const double e = Difference(h[i], exact(x));
      const bool interior = std::min({ x.x, x.y, 1 - x.x, 1 - x.y }) > 0.15;
      error[k][0] = std::max(error[k][0], e);
      if (interior)
      {
        error[k][1] = std::max(error[k][1], e);
      }
    }
  }
  std::cout << "sin(2x)cos(3y), largest error (|H| up to 9) at h = 1/16 and 1/32: everywhere "
            << error[0][0] << " and " << error[1][0] << ", inside " << error[0][1] << " and "
            << error[1][1] << "\n";
  AQM_CHECK(error[1][0] < 0.6 * error[0][0], "the recovery converges, boundary included");
  AQM_CHECK(error[1][1] < 0.6 * error[0][1], "the recovery converges inside");
  AQM_CHECK(error[1][1] < 0.3, "inside, within 0.3 of |H| up to 9 at h = 1/32");
}

void Shape()
{
  // u = x^2 + 100 y^2: |H| = diag(2, 200), the same at every point: aspect ratio 10, long along x.
  auto u = [](Vec2 x) { return x.x * x.x + 100 * x.y * x.y; };
  const aqm::SampledField f = Grid(15, -1.0, 1.0, 0.25, false, u);
  for (const double p : { 0.0, 1.0, 2.0 })
  {
    aqm::HessianMetricOptions o;
    o.TargetElements = 500;
    o.Norm = p;
    aqm::HessianMetricReport r;
    const std::vector<aqm::Metric> m = aqm::HessianMetric(f, o, r);
    double aspect = 0.0, across = 0.0;
    for (const aqm::Metric& mi : m)
    {
      const aqm::Frame fr = aqm::Decompose(mi);
      aspect = std::max(aspect, std::fabs(fr.Aspect() - 10.0));
      across = std::max(across, std::fabs(fr.e1.y));
    }
    std::cout << "x^2 + 100 y^2, p = " << p << ": complexity " << r.Complexity
              << ", aspect ratio off 10 by " << aspect << ", long side off x by " << across << "\n";
    AQM_CHECK(std::fabs(r.Complexity - 500) < 1e-6 * 500, "p " << p << ": the complexity asked");
    AQM_CHECK(aspect < 1e-6, "p " << p << ": aspect ratio sqrt(200 / 2)");
    AQM_CHECK(across < 1e-6, "p " << p << ": the long side along x");
    AQM_CHECK(r.TargetReached && r.ClampedAspect == 0 && r.ClampedMinSize == 0 &&
        r.ClampedMaxSize == 0 && !r.ZeroHessian,
      "p " << p << ": no bound holds");
    // Complexity and the mesher's units: sizes sqrt(area / N) on average.
    const double h2 = aqm::Decompose(m[0]).h2;
    AQM_CHECK(std::fabs(h2 * h2 * 10 * 500 - 4.0) < 1e-6, "p " << p << ": the sizes fill the area");
  }
  // A Hessian varying in size, H = diag(9 exp(3x), 2): the short size (along x) goes as
  // (det H)^(1/(4p+4)) / sqrt(9 exp(3x)), exp(-3x (1 - 1/(2p+2)) / 2); from x = 0.1 to 0.9 at
  // y = 0.5 (points 2 and 18 of row 10; no gradation) by exp(-0.9) for p = 1, exp(-1) for p = 2
  // and exp(-1.2) for p = infinity.
  auto bump = [](Vec2 x) { return std::exp(3 * x.x) + x.y * x.y; };
  const aqm::SampledField g = Grid(21, 0.0, 1.0, 0.0, false, bump);
  const double norms[3] = { 1.0, 2.0, 0.0 }, expected[3] = { -0.9, -1.0, -1.2 };
  for (int k = 0; k < 3; ++k)
  {
    aqm::HessianMetricOptions o;
    o.Norm = norms[k];
    o.Gradation = 1.0;
    aqm::HessianMetricReport r;
    const std::vector<aqm::Metric> m = aqm::HessianMetric(g, o, r);
    const double ratio = aqm::Decompose(m[10 * 21 + 18]).h2 / aqm::Decompose(m[10 * 21 + 2]).h2;
    std::cout << "exp(3x) + y^2, p = " << norms[k] << ": short size at x = 0.9 over x = 0.1 "
              << ratio << " (the law's " << std::exp(expected[k]) << ")\n";
    AQM_CHECK(std::fabs(ratio / std::exp(expected[k]) - 1.0) < 0.03,
      "p " << norms[k] << ": the L^p metric's grading, " << ratio);
  }
}

void Bounds()
{
  auto u = [](Vec2 x) { return x.x * x.x + 1e6 * x.y * x.y; };
  const aqm::SampledField f = Grid(15, -1.0, 1.0, 0.25, false, u);
  aqm::HessianMetricOptions o;
  o.MaxAspectRatio = 50;
  aqm::HessianMetricReport r;
  std::vector<aqm::Metric> m = aqm::HessianMetric(f, o, r);
  double aspect = 0.0;
  for (const aqm::Metric& mi : m)
  {
    aspect = std::max(aspect, aqm::Decompose(mi).Aspect());
  }
  AQM_CHECK(aspect <= 50 * (1 + 1e-9) && aspect > 50 * (1 - 1e-9),
    "the aspect ratio held at 50, got " << aspect);
  AQM_CHECK(r.ClampedAspect == static_cast<int>(f.X.size()), "every point's aspect is bounded");
  AQM_CHECK(std::fabs(r.Complexity - o.TargetElements) < 1e-6 * o.TargetElements,
    "the bounded metric still has the complexity asked");

  // Sizes: at least 0.05 on an area of 4 allows 1600 elements, fewer than the 1e5 asked.
  o.TargetElements = 1e5;
  o.MinSize = 0.05;
  m = aqm::HessianMetric(f, o, r);
  double smallest = 1e300;
  for (const aqm::Metric& mi : m)
  {
    smallest = std::min(smallest, aqm::Decompose(mi).h2);
  }
  std::cout << "sizes at least 0.05: smallest " << smallest << ", complexity " << r.Complexity
            << " of 1e5 asked\n";
  AQM_CHECK(smallest >= 0.05 * (1 - 1e-9), "the smallest size held");
  AQM_CHECK(!r.TargetReached && std::fabs(r.Complexity - 1600) < 1e-6 * 1600,
    "the target not reached is said, the complexity the bound's");
  AQM_CHECK(r.ClampedMinSize == static_cast<int>(f.X.size()), "the bound holds everywhere");

  // A largest size on a field that asks for few elements.
  o = {};
  o.TargetElements = 10;
  o.MaxSize = 0.2;
  m = aqm::HessianMetric(f, o, r);
  double largest = 0.0;
  for (const aqm::Metric& mi : m)
  {
    largest = std::max(largest, aqm::Decompose(mi).h1);
  }
  AQM_CHECK(largest <= 0.2 * (1 + 1e-9), "the largest size held, got " << largest);
  AQM_CHECK(!r.TargetReached && std::fabs(r.Complexity - 100) < 1e-9 * 100,
    "10 elements are too few for sizes <= 0.2: the bound's 4 / 0.2^2, got " << r.Complexity);

  // A dominant negative eigenvalue: |H| = diag(2, 2e6), the long side along x, the aspect ratio
  // held at 50.
  auto saddle = [](Vec2 x) { return x.x * x.x - 1e6 * x.y * x.y; };
  const aqm::SampledField h = Grid(15, -1.0, 1.0, 0.25, false, saddle);
  o = {};
  o.MaxAspectRatio = 50;
  m = aqm::HessianMetric(h, o, r);
  double across = 0.0, off = 0.0;
  for (const aqm::Metric& mi : m)
  {
    const aqm::Frame fr = aqm::Decompose(mi);
    across = std::max(across, std::fabs(fr.e1.y));
    off = std::max(off, std::fabs(fr.Aspect() - 50.0));
  }
  AQM_CHECK(across < 1e-6 && off < 1e-6,
    "a negative dominant eigenvalue: the long side along x (" << across << "), aspect 50");

  // Near a bound, where it flattens the complexity's growth: the target still met (the largest
  // count the smallest size allows is 2,002 on the unit square).
  const aqm::SampledField front = Grid(31, 0.0, 1.0, 0.0, false, FrontLaw);
  o = {};
  o.MinSize = std::sqrt(1.0 / 2002.0);
  m = aqm::HessianMetric(front, o, r);
  AQM_CHECK(r.TargetReached && std::fabs(r.Complexity - 2000) < 1e-4 * 2000,
    "near the smallest size's bound: " << r.Complexity << " for 2000 in " << r.GradationSteps
                                       << " gradations");
  // Nearer still, where the secant steps alone do not bracket the target: 98% and 99% of the
  // 10,000 elements that sizes of at least 0.01 allow, with and without the gradation.
  for (const double share : { 0.98, 0.99 })
  {
    for (const double gradation : { 1.0, 1.3 })
    {
      o = {};
      o.MinSize = 0.01;
      o.TargetElements = share * 10000;
      o.Gradation = gradation;
      m = aqm::HessianMetric(front, o, r);
      AQM_CHECK(r.TargetReached && r.SearchConverged &&
          std::fabs(r.Complexity - o.TargetElements) < 1e-4 * o.TargetElements,
        share << " of the bound's elements, gradation " << gradation << ": " << r.Complexity
              << " for " << o.TargetElements << " in " << r.GradationSteps << " gradations");
    }
  }
}

void Scales()
{
  // The unit square's front scaled by 1e-100 and 1e100 (and offset): the same metric in its units.
  const aqm::SampledField f = Grid(21, 0.0, 1.0, 0.2, false, FrontLaw, 5);
  aqm::HessianMetricReport r;
  const std::vector<aqm::Metric> m = aqm::HessianMetric(f, {}, r);
  for (const double scale : { 1e-100, 1e100 })
  {
    aqm::SampledField g = f;
    for (Vec2& x : g.X)
    {
      x = scale * x + Vec2{ 3.0 * scale, -2.0 * scale };
    }
    aqm::HessianMetricReport rs;
    const std::vector<aqm::Metric> ms = aqm::HessianMetric(g, {}, rs);
    double worst = 0.0;
    for (size_t i = 0; i < m.size(); ++i)
    {
      worst = std::max(worst, Difference(ms[i] * (scale * scale), m[i]) / (m[i].xx + m[i].yy));
    }
    std::cout << "scaled by " << scale << ": complexity " << rs.Complexity << ", metric off by "
              << worst << "\n";
    AQM_CHECK(rs.TargetReached && std::fabs(rs.Complexity - r.Complexity) < 1e-3 * r.Complexity,
      "scaled by " << scale << ": the complexity asked");
    AQM_CHECK(worst < 1e-6, "scaled by " << scale << ": the same metric, off by " << worst);
  }
  // One sliver edge (1e-7 of the diagonal) in a curved field: still curved (the rounding's
  // threshold is each fit's own).
  {
    aqm::SampledField q =
      Grid(15, 0.0, 1.0, 0.0, false, [](Vec2 x) { return x.x * x.x + 3 * x.y * x.y; });
    const int a = static_cast<int>(q.X.size());
    q.X.push_back({ 1.0, 1.0 + 1e-7 });
    q.U.push_back(1.0 + 3 * (1.0 + 1e-7) * (1.0 + 1e-7));
    q.X.push_back({ 0.98, 1.0 + 1e-7 });
    q.U.push_back(0.98 * 0.98 + 3 * (1.0 + 1e-7) * (1.0 + 1e-7));
    q.Cells.push_back({ 15 * 15 - 1, a, a + 1 });
    aqm::HessianMetricReport rq;
    aqm::HessianMetric(q, {}, rq);
    AQM_CHECK(!rq.ZeroHessian, "one sliver edge does not make a curved field linear");
  }
  // A point in no cell (as in files with points used by lines only): no fit, no error.
  aqm::SampledField g = f;
  g.X.push_back({ 0.5, 0.5 });
  g.U.push_back(0.0);
  aqm::HessianMetricReport ru;
  const std::vector<aqm::Metric> mu = aqm::HessianMetric(g, {}, ru);
  AQM_CHECK(ru.UnusedPoints == 1 && mu.back().IsSPD() && mu.back().xx == mu.back().yy &&
      std::fabs(ru.Complexity - r.Complexity) < 1e-3 * r.Complexity,
    "a point in no cell is passed over");
}

void Linear()
{
  auto u = [](Vec2 x) { return 3 * x.x - 2 * x.y + 1; };
  const aqm::SampledField f = Grid(10, 0.0, 2.0, 0.3, false, u);
  aqm::HessianMetricOptions o;
  o.TargetElements = 400;
  aqm::HessianMetricReport r;
  const std::vector<aqm::Metric> m = aqm::HessianMetric(f, o, r);
  AQM_CHECK(r.ZeroHessian, "a linear field is recognised");
  double worst = 0.0;
  for (const aqm::Metric& mi : m)
  {
    // Isotropic, size sqrt(4 / 400) = 0.1: M = 100 I.
    worst = std::max(worst, Difference(mi, aqm::Metric{ 100.0, 0.0, 100.0 }));
  }
  AQM_CHECK(worst < 1e-9 * 100, "a linear field: the uniform metric of the complexity asked");
  // Far from 0, its values' rounding makes a Hessian of noise: still linear.
  for (const double offset : { 1e3, 1e8 })
  {
    auto shifted = [offset](Vec2 x) { return offset + 1e-3 * x.x + 2e-3 * x.y; };
    aqm::HessianMetricReport rs;
    aqm::HessianMetric(Grid(10, 0.0, 2.0, 0.3, false, shifted), o, rs);
    AQM_CHECK(rs.ZeroHessian, "a linear field offset by " << offset << " is recognised");
  }
}

/// The smallest eigenvalue of a - b, relative to a's size.
double SmallestExcess(const aqm::Metric& a, const aqm::Metric& b)
{
  const aqm::Metric d{ a.xx - b.xx, a.xy - b.xy, a.yy - b.yy };
  const double mean = 0.5 * (d.xx + d.yy), r = std::hypot(0.5 * (d.xx - d.yy), d.xy);
  return (mean - r) / (std::fabs(a.xx) + std::fabs(a.yy));
}

void Gradation()
{
  // The intersection holds both metrics (as quadratic forms), and is each where it holds the
  // other.
  aqmtest::Random random(3);
  double worst = 0.0, same = 0.0;
  for (int k = 0; k < 200; ++k)
  {
    auto draw = [&]
    {
      aqm::Frame fr;
      const double t = random.Uniform(0, M_PI);
      fr.e1 = { std::cos(t), std::sin(t) };
      fr.e2 = { -fr.e1.y, fr.e1.x };
      fr.h1 = std::exp(random.Uniform(-3, 3));
      fr.h2 = fr.h1 / std::exp(random.Uniform(0, 4));
      return aqm::Compose(fr);
    };
    const aqm::Metric a = draw(), b = draw();
    const aqm::Metric c = aqm::Intersect(a, b);
    worst = std::min({ worst, SmallestExcess(c, a), SmallestExcess(c, b) });
    same = std::max({ same, Difference(aqm::Intersect(a, a * 4.0), a * 4.0) / (a.xx + a.yy),
      Difference(aqm::Intersect(a * 4.0, a), a * 4.0) / (a.xx + a.yy) });
  }
  AQM_CHECK(worst > -1e-12, "the intersection holds both metrics: " << worst);
  AQM_CHECK(same < 1e-12, "the intersection of nested metrics is the larger: " << same);

  // A size jump, 0.01 in one corner cell and 0.5 elsewhere: after the gradation every edge's end
  // holds its start grown along it, and no metric shrank.
  aqm::SampledField f = Grid(21, 0.0, 1.0, 0.2, false, [](Vec2) { return 0.0; });
  std::vector<aqm::Metric> m(f.X.size());
  for (size_t i = 0; i < f.X.size(); ++i)
  {
    const double h = f.X[i].x < 0.06 && f.X[i].y < 0.06 ? 0.01 : 0.5;
    m[i] = aqm::Metric{ 1 / (h * h), 0.0, 1 / (h * h) };
  }
  const std::vector<aqm::Metric> before = m;
  const int refined = aqm::GradeMetric(f, 1.5, m);
  double violation = 0.0, shrank = 0.0;
  for (const auto& cell : f.Cells)
  {
    for (size_t k = 0; k < cell.size(); ++k)
    {
      for (const auto [i, j] : { std::pair<int, int>{ cell[k], cell[(k + 1) % cell.size()] },
             std::pair<int, int>{ cell[(k + 1) % cell.size()], cell[k] } })
      {
        const double l = m[i].Length(f.X[j] - f.X[i]);
        const double eta = 1 / ((1 + l * std::log(1.5)) * (1 + l * std::log(1.5)));
        violation = std::min(violation, SmallestExcess(m[j], m[i] * eta));
      }
    }
  }
  for (size_t i = 0; i < m.size(); ++i)
  {
    shrank = std::min(shrank, SmallestExcess(m[i], before[i]));
  }
  std::cout << "gradation of a jump 0.01 to 0.5: " << refined << " points refined, worst "
            << "violation " << violation << "\n";
  AQM_CHECK(refined > 20, "the jump is graded: " << refined << " points refined");
  AQM_CHECK(violation > -1e-5, "every edge graded: " << violation);
  AQM_CHECK(shrank > -1e-12, "the gradation only refines: " << shrank);
}

void BadCore()
{
  auto u = [](Vec2 x) { return x.x * x.y; };
  aqm::HessianMetricReport r;
  aqm::SampledField f = Grid(6, 0.0, 1.0, 0.0, false, u);
  f.U[7] = std::nan("");
  AQM_CHECK(ErrorOf([&] { aqm::HessianMetric(f, {}, r); }).find("point 7") != std::string::npos,
    "a NaN value names its point");
  f = Grid(6, 0.0, 1.0, 0.0, false, u);
  f.U.pop_back();
  AQM_CHECK(!ErrorOf([&] { aqm::HessianMetric(f, {}, r); }).empty(), "sizes that do not match");
  f = Grid(6, 0.0, 1.0, 0.0, false, u);
  aqm::HessianMetricOptions o;
  o.MinSize = 1;
  o.MaxSize = 0.5;
  AQM_CHECK(ErrorOf([&] { aqm::HessianMetric(f, o, r); }).find("exceeds") != std::string::npos,
    "bounds that exclude each other");
  o = {};
  o.Norm = 0.5;
  AQM_CHECK(!ErrorOf([&] { aqm::HessianMetric(f, o, r); }).empty(), "p below 1");
  // Points on a line: no area, and no quadratic.
  aqm::SampledField line;
  for (int i = 0; i < 8; ++i)
  {
    line.X.push_back({ 1.0 * i, 2.0 * i });
    line.U.push_back(i * i);
  }
  for (int i = 0; i + 2 < 8; ++i)
  {
    line.Cells.push_back({ i, i + 1, i + 2 });
  }
  AQM_CHECK(!ErrorOf([&] { aqm::HessianMetric(line, {}, r); }).empty(), "collinear points");
  AQM_CHECK(!ErrorOf([&] { aqm::RecoverHessian(line, {}); }).empty(),
    "collinear points determine no quadratic");
}

/// A coarse triangle mesh of [0, 1]^2 (n x n points) carrying `u` as the point array "u", offset
/// by `offset`.
vtkSmartPointer<vtkPolyData> CoarseSolution(
  int n, const std::function<double(Vec2)>& u, double offset = 0.0)
{
  const aqm::SampledField f = Grid(n, 0.0, 1.0, 0.0, false, u);
  std::vector<std::array<double, 3>> pts;
  for (const Vec2& x : f.X)
  {
    pts.push_back({ x.x + offset, x.y + offset, 0.0 });
  }
  std::vector<std::vector<vtkIdType>> polys;
  for (const auto& c : f.Cells)
  {
    polys.push_back({ c[0], c[1], c[2] });
  }
  vtkSmartPointer<vtkPolyData> pd = aqmtest::MakePolyData(pts, polys, {});
  vtkNew<vtkDoubleArray> a;
  a->SetName("u");
  for (const double v : f.U)
  {
    a->InsertNextValue(v);
  }
  pd->GetPointData()->AddArray(a);
  return pd;
}

void BadFilter()
{
  auto u = [](Vec2 x) { return x.x * x.y; };
  struct Case
  {
    const char* What;
    std::function<void(vtkPolyData*, vtkHessianMetric*)> Spoil;
    const char* Expect;
  };
  const Case cases[] = {
    { "no array chosen", [](vtkPolyData*, vtkHessianMetric* h) { h->SetSolutionArray(nullptr); },
      "no solution array" },
    { "a missing array", [](vtkPolyData*, vtkHessianMetric* h) { h->SetSolutionArray("v"); },
      "no point array named 'v'" },
    { "a missing second array", [](vtkPolyData*, vtkHessianMetric* h) { h->AddSolutionArray("w"); },
      "no point array named 'w'" },
    { "a NaN in a component of a second array",
      [](vtkPolyData* pd, vtkHessianMetric* h)
      {
        vtkNew<vtkDoubleArray> v;
        v->SetName("vel");
        v->SetNumberOfComponents(2);
        v->SetNumberOfTuples(pd->GetNumberOfPoints());
        v->Fill(1.0);
        v->SetComponent(5, 1, std::nan(""));
        pd->GetPointData()->AddArray(v);
        h->AddSolutionArray("vel");
      },
      "the value of the field 'vel[1]' at point 5 is not finite" },
    { "a string array",
      [](vtkPolyData* pd, vtkHessianMetric* h)
      {
        vtkNew<vtkStringArray> names;
        names->SetName("names");
        names->SetNumberOfValues(pd->GetNumberOfPoints());
        pd->GetPointData()->AddArray(names);
        h->SetSolutionArray("names");
      },
      "the solution array 'names' is not numeric" },
    { "a NaN value",
      [](vtkPolyData* pd, vtkHessianMetric*)
      { pd->GetPointData()->GetArray("u")->SetComponent(5, 0, std::nan("")); },
      "point 5" },
    { "no 2D cells", [](vtkPolyData* pd, vtkHessianMetric*) { pd->SetPolys(nullptr); },
      "no 2D cells" },
    { "points off the plane",
      [](vtkPolyData* pd, vtkHessianMetric*)
      {
        double x[3];
        pd->GetPoint(3, x);
        x[2] = 0.5;
        pd->GetPoints()->SetPoint(3, x);
      },
      "not planar" },
  };
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkPolyData> pd = CoarseSolution(8, u);
    vtkNew<vtkHessianMetric> h;
    h->SetSolutionArray("u");
    c.Spoil(pd, h);
    h->SetInputData(pd);
    aqmtest::ErrorCapture capture(h);
    h->Update();
    AQM_CHECK(capture.Text.find(c.Expect) != std::string::npos,
      c.What << ": the error names it (got '" << capture.Text << "')");
    AQM_CHECK(h->GetOutput()->GetNumberOfPoints() == 0, c.What << ": empty output");
  }
  // A linear field: a warning, and a metric.
  vtkNew<vtkHessianMetric> h;
  h->SetInputData(CoarseSolution(8, [](Vec2 x) { return x.x - x.y; }));
  h->SetSolutionArray("u");
  aqmtest::ErrorCapture capture(h);
  h->Update();
  AQM_CHECK(capture.Warnings == 1 && capture.Text.find("linear") != std::string::npos,
    "a linear field is warned of");
  AQM_CHECK(h->GetOutput()->GetPointData()->GetArray("Metric"), "a linear field has a metric");
}

/// The L2 norm of u minus its bilinear interpolant on the quads of `mesh` (3 x 3 Gauss points).
double InterpolationError(vtkUnstructuredGrid* mesh, const std::function<double(Vec2)>& u)
{
  const double g[3] = { -std::sqrt(0.6), 0.0, std::sqrt(0.6) },
               w[3] = { 5.0 / 9, 8.0 / 9, 5.0 / 9 };
  double sum = 0.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    Vec2 x[4];
    double v[4];
    for (int k = 0; k < 4; ++k)
    {
      double p[3];
      mesh->GetPoint(mesh->GetCell(c)->GetPointId(k), p);
      x[k] = { p[0], p[1] };
      v[k] = u(x[k]);
    }
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        const double s = g[i], t = g[j];
        const double n[4] = { (1 - s) * (1 - t) / 4, (1 + s) * (1 - t) / 4, (1 + s) * (1 + t) / 4,
          (1 - s) * (1 + t) / 4 };
        const double ns[4] = { -(1 - t) / 4, (1 - t) / 4, (1 + t) / 4, -(1 + t) / 4 };
        const double nt[4] = { -(1 - s) / 4, -(1 + s) / 4, (1 + s) / 4, (1 - s) / 4 };
        Vec2 at, ds, dt;
        double uh = 0.0;
        for (int k = 0; k < 4; ++k)
        {
          at = at + n[k] * x[k];
          ds = ds + ns[k] * x[k];
          dt = dt + nt[k] * x[k];
          uh += n[k] * v[k];
        }
        const double e = u(at) - uh;
        sum += w[i] * w[j] * e * e * aqm::Cross(ds, dt);
      }
    }
  }
  return std::sqrt(sum);
}

void Pipeline(const std::string& data)
{
  // The bundled front (Data/front_solution.vtp: y = 0.5 + 0.15 sin(2 pi x) on 31 x 31 points).
  const double target = 1500;
  vtkSmartPointer<vtkPolyData> pd = aqmtest::ReadCase(data, "front_solution.vtp");
  vtkNew<vtkHessianMetric> h;
  h->SetInputData(pd);
  h->SetSolutionArray("u");
  h->SetTargetElements(target);
  vtkNew<vtkAnisotropicQuadMesher> mesher;
  mesher->SetInputConnection(h->GetOutputPort());
  mesher->SetMetricMode(vtkAnisotropicQuadMesher::TENSOR);
  mesher->SetTensorArray("Metric");
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  const std::string summary = aqmtest::FieldString(h->GetOutput(), "HessianMetric");
  const std::string quality = aqmtest::FieldString(mesh, "MeshQuality");
  const std::string validity = aqmtest::FieldString(mesh, "MeshValidity");
  vtkDataArray* metric = h->GetOutput()->GetPointData()->GetArray("Metric");
  double aspect = 0.0;
  for (vtkIdType i = 0; metric && i < metric->GetNumberOfTuples(); ++i)
  {
    double t[9];
    metric->GetTuple(i, t);
    aspect = std::max(aspect, aqm::Decompose(aqm::Metric{ t[0], t[1], t[4] }).Aspect());
  }
  const double quads = static_cast<double>(mesh->GetNumberOfCells());
  std::cout << "front: " << summary << "\n  largest aspect ratio " << aspect << ", " << quads
            << " quads, " << validity << "\n  " << quality << "\n";
  AQM_CHECK(aqmtest::IsValidMesh(validity), "the front's mesh is valid: " << validity);
  AQM_CHECK(validity.find("area 1 for a domain of 1 (") != std::string::npos,
    "the validity check's areas in the input's units (the unit square's)");
  AQM_CHECK(quads > 0.8 * target && quads < 1.25 * target,
    "about the elements asked: " << quads << " for " << target);
  AQM_CHECK(aspect > 5, "the metric is anisotropic at the front: " << aspect);
  AQM_CHECK(std::fabs(aqmtest::JsonNumber(quality, "MetricArea") - target) < 0.01 * target,
    "the mesher's metric area is the complexity asked");
  AQM_CHECK(aqmtest::JsonNumber(quality, "EdgesInBand") > 0.9, "the mesh follows the metric");
  AQM_CHECK(aqmtest::JsonNumber(quality, "MetricJacobianMin") > 0.3, "no poor quad in the metric");
  // (2.3 degrees when measured on 2026-12-24; an earlier version's global alignment solve kept
  // no round on a front of width 1/8 on 21 x 21 points, 7.1 degrees, where it now keeps round 19,
  // 1.8 degrees: docs/limits.md.)
  AQM_CHECK(aqmtest::JsonNumber(quality, "AlignmentMedian") < 5.0, "aligned with the front");

  // What the adaptation is for: the front's interpolation error, against a uniform mesh of at
  // least as many quads (1,422 against 1,600 when measured: 3.2 times smaller).
  vtkNew<vtkAnisotropicQuadMesher> uniform;
  uniform->SetInputData(pd);
  uniform->SetUniformSize(0.92 / std::sqrt(quads));
  uniform->Update();
  const double adaptedError = InterpolationError(mesh, FrontLaw);
  const double uniformError = InterpolationError(uniform->GetOutput(), FrontLaw);
  std::cout << "  interpolation error (L2): " << adaptedError << " on the adapted mesh, "
            << uniformError << " on " << uniform->GetOutput()->GetNumberOfCells()
            << " uniform quads\n";
  AQM_CHECK(
    uniform->GetOutput()->GetNumberOfCells() >= quads, "the uniform mesh has no fewer quads");
  AQM_CHECK(adaptedError < 0.5 * uniformError,
    "the adapted mesh interpolates the front better: " << adaptedError << " against "
                                                       << uniformError);

  // The loop's next turn straight from the mesher's output (an unstructured grid of quads): the
  // front sampled at its points, its Hessian, meshed again.
  vtkNew<vtkUnstructuredGrid> turn;
  turn->ShallowCopy(mesh);
  vtkNew<vtkDoubleArray> sampled;
  sampled->SetName("u");
  for (vtkIdType i = 0; i < turn->GetNumberOfPoints(); ++i)
  {
    double p[3];
    turn->GetPoint(i, p);
    sampled->InsertNextValue(FrontLaw({ p[0], p[1] }));
  }
  turn->GetPointData()->AddArray(sampled);
  vtkNew<vtkHessianMetric> h2;
  h2->SetInputData(turn);
  h2->SetSolutionArray("u");
  h2->SetTargetElements(target);
  vtkNew<vtkAnisotropicQuadMesher> again;
  again->SetInputConnection(h2->GetOutputPort());
  again->SetMetricMode(vtkAnisotropicQuadMesher::TENSOR);
  again->SetTensorArray("Metric");
  again->Update();
  const double quads2 = static_cast<double>(again->GetOutput()->GetNumberOfCells());
  const double error2 = InterpolationError(again->GetOutput(), FrontLaw);
  std::cout << "  the next turn, from the mesher's output: " << quads2 << " quads, L2 error "
            << error2 << "\n";
  AQM_CHECK(aqmtest::IsValidMesh(aqmtest::FieldString(again->GetOutput(), "MeshValidity")) &&
      quads2 > 0.8 * target && quads2 < 1.25 * target && error2 < 0.5 * uniformError,
    "the mesher's output meshed again from its Hessian");
  // A 3D cell in the domain: an error naming it, an empty mesh.
  vtkNew<vtkUnstructuredGrid> solid;
  solid->DeepCopy(turn);
  const vtkIdType tet[4] = { 0, 1, 2, 3 };
  solid->InsertNextCell(VTK_TETRA, 4, tet);
  vtkNew<vtkAnisotropicQuadMesher> refuse;
  refuse->SetInputData(solid);
  aqmtest::ErrorCapture capture(refuse);
  refuse->Update();
  AQM_CHECK(capture.Text.find("is a vtkTetra: the domain takes") != std::string::npos &&
      refuse->GetOutput()->GetNumberOfCells() == 0,
    "a tetrahedron in the domain: '" << capture.Text << "'");

  auto front = [](Vec2 x) { return std::tanh(8.0 * (x.y - 0.5 - 0.1 * std::sin(2 * M_PI * x.x))); };
  pd = CoarseSolution(21, front);
  h->SetInputData(pd);
  h->Update();
  metric = h->GetOutput()->GetPointData()->GetArray("Metric");
  // Offset by 1e9: the same metric, to what the coordinates keep (1e9 + x holds x to 1.2e-7, a
  // relative 2.4e-6 of the coarse mesh's step, which the second differences amplify).
  vtkNew<vtkHessianMetric> far;
  far->SetInputData(CoarseSolution(21, front, 1e9));
  far->SetSolutionArray("u");
  far->SetTargetElements(target);
  far->Update();
  vtkDataArray* m2 = far->GetOutput()->GetPointData()->GetArray("Metric");
  double worst = 0.0;
  for (vtkIdType i = 0; metric && m2 && i < metric->GetNumberOfTuples(); ++i)
  {
    double a[9], b[9];
    metric->GetTuple(i, a);
    m2->GetTuple(i, b);
    for (const int k : { 0, 1, 4 })
    {
      worst = std::max(worst, std::fabs(a[k] - b[k]) / (std::fabs(a[0]) + std::fabs(a[4])));
    }
  }
  AQM_CHECK(metric && m2 && worst < 1e-3, "offset by 1e9, the same metric: difference " << worst);
}
/// The bundled front's law turned by 90 degrees: a front along x = 0.5 + 0.15 sin(2 pi y).
double CrossingLaw(Vec2 x)
{
  return aqmcases::FrontLaw(x.y, x.x);
}

/// The angle in degrees between the long sides of two metrics.
double LongSideAngle(const aqm::Metric& a, const aqm::Metric& b)
{
  const aqm::Frame fa = aqm::Decompose(a), fb = aqm::Decompose(b);
  return std::acos(std::min(1.0, std::fabs(aqm::Dot(fa.e1, fb.e1)))) * 180.0 / M_PI;
}

void SeveralFields(const std::string& data)
{
  // The core: the same field again, scaled and offset, changes nothing (each field in units of
  // its range; the intersection of a metric with itself is itself), a linear one neither.
  aqm::SampledField f = Grid(31, 0.0, 1.0, 0.0, false, FrontLaw);
  aqm::HessianMetricOptions o;
  o.TargetElements = 1500;
  aqm::HessianMetricReport r1, r2, r3;
  const std::vector<aqm::Metric> one = aqm::HessianMetric(f, o, r1);
  aqm::SampledField twice = f;
  twice.Others.emplace_back();
  for (const double u : f.U)
  {
    twice.Others.back().push_back(1000.0 * u + 5.0);
  }
  const std::vector<aqm::Metric> same = aqm::HessianMetric(twice, o, r2);
  const double worst = RelativeDifference(one, same);
  AQM_CHECK(r2.Fields == 2 && r2.LinearFields == 0 && worst < 1e-9,
    "a field given twice, times 1000 plus 5: the same metric (difference " << worst << ")");
  aqm::SampledField linear = f;
  linear.Others.emplace_back();
  for (const Vec2& x : f.X)
  {
    linear.Others.back().push_back(x.x - 2.0 * x.y);
  }
  const std::vector<aqm::Metric> withLinear = aqm::HessianMetric(linear, o, r3);
  bool identical = true;
  for (size_t i = 0; i < one.size(); ++i)
  {
    identical = identical && Difference(one[i], withLinear[i]) == 0.0;
  }
  AQM_CHECK(r3.LinearFields == 1 && !r3.ZeroHessian && identical,
    "a linear second field is left out: the first field's metric");
  // Noise about a constant (1 + 1e-13 rand) and about 0 in an array whose other field is of
  // size 1 (1e-17 rand): constant, left out (ranged to 1, noise would have a Hessian as large as
  // any field's).
  aqmtest::Random random(3);
  for (const double level : { 1e-13, 1e-17 })
  {
    aqm::SampledField noisy = f;
    noisy.Others.emplace_back();
    for (size_t i = 0; i < f.X.size(); ++i)
    {
      noisy.Others.back().push_back((level > 1e-15 ? 1.0 : 0.0) + level * random.Uniform(0, 1));
    }
    noisy.Array = { 0, 0 }; // one array: the noise is its second component
    aqm::HessianMetricReport rn;
    const std::vector<aqm::Metric> withNoise = aqm::HessianMetric(noisy, o, rn);
    bool same = true;
    for (size_t i = 0; i < one.size(); ++i)
    {
      same = same && Difference(one[i], withNoise[i]) == 0.0;
    }
    AQM_CHECK(rn.ConstantFields == 1 && rn.LinearFields == 0 && same,
      "noise of " << level << " as a second field: constant, left out");
  }
  // The front plus 1e9 (its variation 2e-9 of its magnitude, seven digits): still a field.
  aqm::SampledField offset = f;
  for (double& u : offset.U)
  {
    u += 1e9;
  }
  aqm::HessianMetricReport ro;
  const std::vector<aqm::Metric> shifted = aqm::HessianMetric(offset, o, ro);
  const double drift = RelativeDifference(one, shifted);
  AQM_CHECK(ro.ConstantFields == 0 && !ro.ZeroHessian && drift < 0.02,
    "the front plus 1e9 is a field, its metric the front's (apart by " << drift << ")");

  // Two crossing fronts: the complexity asked in all, and away from the crossing each front's
  // own metric's shape (its long side and aspect ratio: the other field's Hessian is small
  // there), before the gradation (which spreads the other front's small sizes: with it, the
  // long sides turn by up to 8.9 degrees, the aspect ratio by a factor 1.11).
  aqm::SampledField cross = f;
  cross.Others.emplace_back();
  for (const Vec2& x : f.X)
  {
    cross.Others.back().push_back(CrossingLaw(x));
  }
  aqm::SampledField turned = f;
  turned.U = cross.Others.back();
  aqm::HessianMetricReport rc, rt, rf;
  o.Gradation = 1.0;
  const std::vector<aqm::Metric> both = aqm::HessianMetric(cross, o, rc);
  const std::vector<aqm::Metric> first = aqm::HessianMetric(f, o, rf);
  const std::vector<aqm::Metric> second = aqm::HessianMetric(turned, o, rt);
  AQM_CHECK(
    rc.TargetReached && std::fabs(rc.Complexity - o.TargetElements) < 1e-3 * o.TargetElements,
    "two fields: the complexity asked (" << rc.Complexity << ")");
  double angleFirst = 0.0, angleSecond = 0.0, ratioFirst = 1.0, ratioSecond = 1.0;
  int onFirst = 0, onSecond = 0;
  for (size_t i = 0; i < f.X.size(); ++i)
  {
    const Vec2 x = f.X[i];
    const double toFirst = std::fabs(x.y - 0.5 - 0.15 * std::sin(2 * M_PI * x.x));
    const double toSecond = std::fabs(x.x - 0.5 - 0.15 * std::sin(2 * M_PI * x.y));
    const double a = aqm::Decompose(both[i]).Aspect();
    if (toFirst < 0.04 && toSecond > 0.3)
    {
      ++onFirst;
      angleFirst = std::max(angleFirst, LongSideAngle(both[i], first[i]));
      ratioFirst = std::max({ ratioFirst, a / aqm::Decompose(first[i]).Aspect(),
        aqm::Decompose(first[i]).Aspect() / a });
    }
    if (toSecond < 0.04 && toFirst > 0.3)
    {
      ++onSecond;
      angleSecond = std::max(angleSecond, LongSideAngle(both[i], second[i]));
      ratioSecond = std::max({ ratioSecond, a / aqm::Decompose(second[i]).Aspect(),
        aqm::Decompose(second[i]).Aspect() / a });
    }
  }
  std::cout << "two fronts: on the first alone (" << onFirst << " points) the long side within "
            << angleFirst << " degrees of its own metric's, the aspect ratio within a factor "
            << ratioFirst << "; on the second (" << onSecond << ") " << angleSecond << " and "
            << ratioSecond << "\n";
  AQM_CHECK(onFirst > 10 && onSecond > 10 && angleFirst < 0.5 && angleSecond < 0.5 &&
      ratioFirst < 1.01 && ratioSecond < 1.01,
    "away from the crossing, each front's own shape");
  // Three fields: the same metric in any order (pairwise intersection is not associative: the
  // mean over every order; u and v are mirror images, so their determinants tie on the diagonal,
  // where an order by determinant left 2% between the two orders). With the gradation.
  o.Gradation = 1.3;
  aqm::SampledField three = cross, reversed = f;
  three.Others.emplace_back();
  for (const Vec2& x : f.X)
  {
    three.Others.back().push_back(std::tanh(6.0 * (x.x + x.y - 1.0)) + 0.3 * x.x * x.x);
  }
  reversed.U = three.Others[1];
  reversed.Others = { three.Others[0], three.U };
  aqm::HessianMetricReport r3a, r3b;
  const std::vector<aqm::Metric> m3a = aqm::HessianMetric(three, o, r3a);
  const std::vector<aqm::Metric> m3b = aqm::HessianMetric(reversed, o, r3b);
  const double apart = RelativeDifference(m3a, m3b);
  AQM_CHECK(r3a.Fields == 3 && apart < 1e-9,
    "three fields in two orders: the same metric (apart by " << apart << ")");
  // Four (every order averaged) and five (in the order of the determinants; u and v tie on the
  // diagonal, where an order of the fields broke the tie) fields, in two orders each.
  for (const int k : { 4, 5 })
  {
    aqm::SampledField many = three;
    many.Others.emplace_back();
    for (const Vec2& x : f.X)
    {
      many.Others.back().push_back(std::sin(3.0 * x.x) * std::cos(2.0 * x.y));
    }
    if (k == 5)
    {
      many.Others.emplace_back();
      for (const Vec2& x : f.X)
      {
        many.Others.back().push_back(std::exp(-8.0 * ((x.x - 0.3) * (x.x - 0.3) + x.y * x.y)));
      }
    }
    aqm::SampledField turnedAround = many;
    std::vector<std::vector<double>> all{ many.U };
    all.insert(all.end(), many.Others.begin(), many.Others.end());
    std::reverse(all.begin(), all.end());
    turnedAround.U = all[0];
    turnedAround.Others.assign(all.begin() + 1, all.end());
    aqm::HessianMetricReport ra, rb;
    const std::vector<aqm::Metric> ma = aqm::HessianMetric(many, o, ra);
    const std::vector<aqm::Metric> mb = aqm::HessianMetric(turnedAround, o, rb);
    const double off = RelativeDifference(ma, mb);
    AQM_CHECK(ra.Fields == k && ra.LinearFields == 0 && ra.ConstantFields == 0 && off < 1e-9,
      k << " fields in two orders: the same metric (apart by " << off << ")");
  }

  // The filter: two arrays, or one array of two components, the same metric; meshed, both
  // fronts interpolated better than on a mesh adapted to one of them only.
  vtkSmartPointer<vtkPolyData> pd = aqmtest::ReadCase(data, "front_solution.vtp");
  vtkNew<vtkDoubleArray> v, uv;
  v->SetName("v");
  uv->SetName("uv");
  uv->SetNumberOfComponents(2);
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    v->InsertNextValue(CrossingLaw({ p[0], p[1] }));
    uv->InsertNextTuple2(pd->GetPointData()->GetArray("u")->GetComponent(i, 0), v->GetValue(i));
  }
  pd->GetPointData()->AddArray(v);
  pd->GetPointData()->AddArray(uv);
  auto adapt = [&](const std::vector<const char*>& names)
  {
    vtkNew<vtkHessianMetric> h;
    h->SetInputData(pd);
    for (const char* name : names)
    {
      h->AddSolutionArray(name);
    }
    h->SetTargetElements(1500);
    h->Update();
    vtkSmartPointer<vtkDataSet> out = h->GetOutput();
    return out;
  };
  vtkSmartPointer<vtkDataSet> twoArrays = adapt({ "u", "v" }), vector = adapt({ "uv" });
  vtkDataArray* ma = twoArrays->GetPointData()->GetArray("Metric");
  vtkDataArray* mb = vector->GetPointData()->GetArray("Metric");
  bool equal = ma && mb && ma->GetNumberOfTuples() == mb->GetNumberOfTuples();
  for (vtkIdType i = 0; equal && i < ma->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < 9; ++k)
    {
      equal = equal && ma->GetComponent(i, k) == mb->GetComponent(i, k);
    }
  }
  AQM_CHECK(equal, "arrays u and v, or the array (u, v): the same metric");
  // A z component of 0, and 1e-17 noise in it: left out silently, the same metric as (u, v).
  for (const double level : { 0.0, 1e-17 })
  {
    vtkNew<vtkDoubleArray> vel;
    vel->SetName("vel");
    vel->SetNumberOfComponents(3);
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    {
      vel->InsertNextTuple3(
        uv->GetComponent(i, 0), uv->GetComponent(i, 1), level * random.Uniform(-1.0, 1.0));
    }
    pd->GetPointData()->AddArray(vel);
    vtkNew<vtkHessianMetric> h;
    h->SetInputData(pd);
    h->AddSolutionArray("vel");
    h->SetTargetElements(1500);
    aqmtest::ErrorCapture capture(h);
    h->Update();
    vtkDataArray* mv = h->GetOutput()->GetPointData()->GetArray("Metric");
    bool same = mv && mv->GetNumberOfTuples() == ma->GetNumberOfTuples();
    for (vtkIdType i = 0; same && i < mv->GetNumberOfTuples(); ++i)
    {
      for (int k = 0; k < 9; ++k)
      {
        same = same && mv->GetComponent(i, k) == ma->GetComponent(i, k);
      }
    }
    AQM_CHECK(same && capture.Count == 0 &&
        aqmtest::FieldString(h->GetOutput(), "HessianMetric").find("\"ConstantFields\": 1") !=
          std::string::npos,
      "a velocity's z component of " << level << ": left out silently ('" << capture.Text << "')");
  }
  // In single precision the rounding is float's: a float velocity whose z is 1e-7 noise gives the
  // float (u, v)'s metric.
  {
    vtkNew<vtkFloatArray> flat, vel;
    flat->SetName("uvFloat");
    flat->SetNumberOfComponents(2);
    vel->SetName("velFloat");
    vel->SetNumberOfComponents(3);
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    {
      flat->InsertNextTuple2(uv->GetComponent(i, 0), uv->GetComponent(i, 1));
      vel->InsertNextTuple3(
        uv->GetComponent(i, 0), uv->GetComponent(i, 1), 1e-7 * random.Uniform(-1.0, 1.0));
    }
    pd->GetPointData()->AddArray(flat);
    pd->GetPointData()->AddArray(vel);
    vtkSmartPointer<vtkDataSet> a2 = adapt({ "uvFloat" }), a3 = adapt({ "velFloat" });
    vtkDataArray* m2 = a2->GetPointData()->GetArray("Metric");
    vtkDataArray* m3 = a3->GetPointData()->GetArray("Metric");
    bool same = m2 && m3 && m2->GetNumberOfTuples() == m3->GetNumberOfTuples();
    for (vtkIdType i = 0; same && i < m2->GetNumberOfTuples(); ++i)
    {
      same = m2->GetComponent(i, 0) == m3->GetComponent(i, 0) &&
        m2->GetComponent(i, 1) == m3->GetComponent(i, 1) &&
        m2->GetComponent(i, 4) == m3->GetComponent(i, 4);
    }
    AQM_CHECK(same, "a float velocity's z of 1e-7 noise: left out, the float (u, v)'s metric");
  }
  // SolutionArray comes first (its Hessian is the one written), names given twice count once,
  // and ClearSolutionArrays empties the list.
  {
    vtkNew<vtkHessianMetric> h;
    h->SetInputData(pd);
    h->AddSolutionArray("v");
    h->AddSolutionArray("u");
    h->AddSolutionArray("v");
    h->SetSolutionArray("u");
    h->SetTargetElements(1500);
    h->Update();
    vtkNew<vtkHessianMetric> hu;
    hu->SetInputData(pd);
    hu->SetSolutionArray("u");
    hu->Update();
    vtkDataArray* ha = h->GetOutput()->GetPointData()->GetArray("Hessian");
    vtkDataArray* hb = hu->GetOutput()->GetPointData()->GetArray("Hessian");
    bool first = ha && hb;
    for (vtkIdType i = 0; first && i < ha->GetNumberOfTuples(); ++i)
    {
      first = ha->GetComponent(i, 0) == hb->GetComponent(i, 0) &&
        ha->GetComponent(i, 1) == hb->GetComponent(i, 1);
    }
    AQM_CHECK(first &&
        aqmtest::FieldString(h->GetOutput(), "HessianMetric").find("\"Fields\": 2") !=
          std::string::npos,
      "SolutionArray first, names given twice once: two fields, u's Hessian written");
    h->ClearSolutionArrays();
    AQM_CHECK(h->GetNumberOfSolutionArrays() == 0 && h->GetSolutionArrayName(0) == nullptr,
      "ClearSolutionArrays empties the list");
  }
  // None named: the active point scalars (the file's u).
  vtkSmartPointer<vtkDataSet> byDefault = adapt({}), byName = adapt({ "u" });
  ma = byDefault->GetPointData()->GetArray("Metric");
  mb = byName->GetPointData()->GetArray("Metric");
  equal = ma && mb && ma->GetNumberOfTuples() == mb->GetNumberOfTuples();
  for (vtkIdType i = 0; equal && i < ma->GetNumberOfTuples(); ++i)
  {
    equal = ma->GetComponent(i, 0) == mb->GetComponent(i, 0) &&
      ma->GetComponent(i, 1) == mb->GetComponent(i, 1) &&
      ma->GetComponent(i, 4) == mb->GetComponent(i, 4);
  }
  AQM_CHECK(equal, "no array named: the active scalars' metric");
  AQM_CHECK(
    aqmtest::FieldString(twoArrays, "HessianMetric").find("\"Fields\": 2") != std::string::npos,
    "the summary counts two fields");
  auto mesh = [](vtkDataSet* adapted)
  {
    vtkNew<vtkAnisotropicQuadMesher> mesher;
    mesher->SetInputData(adapted);
    mesher->SetMetricMode(vtkAnisotropicQuadMesher::TENSOR);
    mesher->SetTensorArray("Metric");
    mesher->Update();
    vtkSmartPointer<vtkUnstructuredGrid> out = mesher->GetOutput();
    return out;
  };
  vtkSmartPointer<vtkUnstructuredGrid> meshBoth = mesh(twoArrays), meshU = mesh(adapt({ "u" })),
                                       meshV = mesh(adapt({ "v" }));
  const double eu[3] = { InterpolationError(meshBoth, FrontLaw),
    InterpolationError(meshU, FrontLaw), InterpolationError(meshV, FrontLaw) };
  const double ev[3] = { InterpolationError(meshBoth, CrossingLaw),
    InterpolationError(meshU, CrossingLaw), InterpolationError(meshV, CrossingLaw) };
  std::cout << "two fronts meshed (" << meshBoth->GetNumberOfCells() << " quads; "
            << meshU->GetNumberOfCells() << " and " << meshV->GetNumberOfCells()
            << " for one front): L2 error of u " << eu[0] << " (" << eu[1] << " adapted to u, "
            << eu[2] << " to v), of v " << ev[0] << " (" << ev[1] << ", " << ev[2] << ")\n";
  AQM_CHECK(aqmtest::IsValidMesh(aqmtest::FieldString(meshBoth, "MeshValidity")),
    "the mesh of two fronts is valid");
  AQM_CHECK(meshBoth->GetNumberOfCells() > 0.8 * 1500 && meshBoth->GetNumberOfCells() < 1.25 * 1500,
    "two fronts: about the elements asked");
  AQM_CHECK(eu[0] < 0.5 * eu[2] && ev[0] < 0.5 * ev[1],
    "both fronts interpolated better than on the mesh adapted to the other");
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestHessianMetric DATA_DIR\n";
    return 2;
  }
  Exactness();
  Convergence();
  Shape();
  Bounds();
  Linear();
  Scales();
  Gradation();
  BadCore();
  BadFilter();
  Pipeline(argv[1]);
  SeveralFields(argv[1]);
  return aqmtest::Finish("TestHessianMetric");
}
