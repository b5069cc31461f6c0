// Unit tests of the metric tensor algebra and of the metric fields' interpolation.
#include "Core/aqmMetric.h"
#include "Core/aqmMetricField.h"
#include "aqmTest.h"

#include <cmath>
#include <random>

using namespace aqm;

int main()
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), logSize(-6.0, 6.0),
    logAspect(0.0, 4.0);
  for (int k = 0; k < 1000; ++k)
  {
    const double a = angle(rng), h = std::exp(logSize(rng)), r = std::exp(logAspect(rng));
    const Vec2 x2{ std::cos(a), std::sin(a) };
    const Metric m = FromDirectionSizeAspect(x2, h, r);
    AQM_CHECK(m.IsSPD(), "metric from direction/size/aspect is SPD");
    // A step h along X2 and h*r across it both have metric length 1.
    AQM_CHECK(std::fabs(m.Length(h * x2) - 1.0) < 1e-9, "unit length along X2");
    AQM_CHECK(
      std::fabs(m.Length((h * r) * Vec2{ -x2.y, x2.x }) - 1.0) < 1e-9, "unit length across X2");
    const Frame f = Decompose(m);
    AQM_CHECK(std::fabs(f.h2 - h) < 1e-9 * h && std::fabs(f.h1 - h * r) < 1e-9 * h * r, "sizes");
    AQM_CHECK(f.h1 >= f.h2, "h1 is the long side");
    AQM_CHECK(std::fabs(Cross(f.e1, f.e2) - 1.0) < 1e-12, "right-handed orthonormal frame");
    if (r > 1.01)
    {
      AQM_CHECK(std::fabs(Dot(f.e2, x2)) > 1.0 - 1e-9, "e2 is the short-side direction X2");
    }
    const Metric back = Compose(f);
    const double s = std::fabs(m.xx) + std::fabs(m.yy);
    AQM_CHECK(
      std::fabs(back.xx - m.xx) + std::fabs(back.xy - m.xy) + std::fabs(back.yy - m.yy) < 1e-9 * s,
      "compose(decompose(M)) = M");
    const Metric e = Exp(Log(m));
    AQM_CHECK(std::fabs(e.xx - m.xx) + std::fabs(e.xy - m.xy) + std::fabs(e.yy - m.yy) < 1e-8 * s,
      "exp(log(M)) = M");
  }
  AQM_CHECK(!Metric({ 1.0, 2.0, 1.0 }).IsSPD(), "indefinite metric rejected");
  AQM_CHECK(!Metric({ NAN, 0.0, 1.0 }).IsSPD(), "NaN metric rejected");

  // Log-Euclidean interpolation between perpendicular 1:20 tensors on a two-triangle mesh stays SPD
  // and gives the geometric mean of the determinants (linear interpolation of M would not).
  const Metric a = FromDirectionSizeAspect({ 1, 0 }, 1.0, 20.0),
               b = FromDirectionSizeAspect({ 0, 1 }, 1.0, 20.0);
  MeshMetricField field({ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } },
    { { { 0, 1, 2 } }, { { 0, 2, 3 } } }, { a, b, b, a });
  for (int k = 0; k <= 10; ++k)
  {
    const Metric m = field.At({ 0.1 * k, 0.5 });
    AQM_CHECK(m.IsSPD(), "interpolated metric is SPD");
    AQM_CHECK(
      std::fabs(m.Det() - a.Det()) < 1e-9 * a.Det(), "log-Euclidean keeps det between equal dets");
  }
  const Metric mid = field.At({ 0.5, 0.5 });
  const Frame fm = Decompose(mid);
  AQM_CHECK(
    std::fabs(fm.h1 / fm.h2 - 1.0) < 1e-6, "halfway between perpendicular tensors: isotropic");
  AQM_CHECK(std::fabs(fm.h1 - std::sqrt(20.0)) < 1e-6, "of the geometric-mean size");

  // Laplacian smoothing reproduces a constant field and interpolates between two data values.
  GridMetricField grid({ 0, 0 }, { 1, 1 }, { { 0, 0.5 }, { 1, 0.5 } },
    { Metric{ 1.0, 0.0, 1.0 }, Metric{ 4.0, 0.0, 4.0 } }, 32);
  const Metric g = grid.At({ 0.5, 0.5 });
  AQM_CHECK(
    g.IsSPD() && g.xx > 1.0 && g.xx < 4.0 && std::fabs(g.xy) < 1e-9, "smoothed field in between");
  return aqmtest::Finish("TestMetric");
}
