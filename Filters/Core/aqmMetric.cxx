#include "aqmMetric.h"

#include <cmath>

namespace aqm
{
/// Closed form for the symmetric 2x2 matrix [[a, b], [b, c]]: the eigenvalue of the larger
/// magnitude without cancellation, the other as det / it, the eigenvectors by the half-angle
/// formulas from cos 2t = (a - c) / r, sin 2t = 2b / r (the branch that never divides by a small
/// number). Five times faster than Eigen's computeDirect here, and as accurate (relative eigenvalue
/// differences 1e-14, residuals 6e-16 of the larger eigenvalue on 2e6 random SPD tensors of
/// anisotropy up to e^4).
Eigensystem SymmetricEigen(const Metric& m)
{
  const double d = m.xx - m.yy, r = std::sqrt(d * d + 4.0 * m.xy * m.xy);
  const double mean = 0.5 * (m.xx + m.yy);
  Eigensystem e;
  // The eigenvalue of the larger magnitude first (no cancellation), the other from the determinant
  // (logarithms of tensors are symmetric but not definite).
  if (mean >= 0.0)
  {
    e.l2 = mean + 0.5 * r;
    e.l1 = e.l2 != 0.0 ? m.Det() / e.l2 : 0.0;
  }
  else
  {
    e.l1 = mean - 0.5 * r;
    e.l2 = m.Det() / e.l1;
  }
  if (r == 0.0)
  {
    e.v1 = { 1.0, 0.0 };
  }
  else
  {
    // (c, s) is the eigenvector of l2, at angle t; v1 is perpendicular to it.
    const double cos2 = d / r, sin2 = 2.0 * m.xy / r;
    double c, s;
    if (cos2 >= 0.0)
    {
      c = std::sqrt(0.5 * (1.0 + cos2));
      s = sin2 / (2.0 * c);
    }
    else
    {
      s = std::sqrt(0.5 * (1.0 - cos2));
      c = sin2 / (2.0 * s);
    }
    // The sign: v1 at an angle in (-45, 135] degrees, as Eigen's solver gives it. The packing's
    // frontal growth follows the seed's orientation, and the two orientations pack differently
    // (BenchmarkPacking's rotating field: 1.010 and 1.055 times the predicted node count).
    e.v1 = c - s > 0.0 ? Vec2{ -s, c } : Vec2{ s, -c };
  }
  e.v2 = { -e.v1.y, e.v1.x };
  return e;
}

Metric FromEigen(double l1, Vec2 v1, double l2, Vec2 v2)
{
  return { l1 * v1.x * v1.x + l2 * v2.x * v2.x, l1 * v1.x * v1.y + l2 * v2.x * v2.y,
    l1 * v1.y * v1.y + l2 * v2.y * v2.y };
}

bool Metric::IsSPD() const
{
  if (!(std::isfinite(xx) && std::isfinite(xy) && std::isfinite(yy) && xx > 0.0 && yy > 0.0))
  {
    return false;
  }
  // The determinant of M / max(xx, yy): the same sign, without its underflow at sizes of 1e100.
  const double s = 1.0 / std::max(xx, yy);
  return (xx * s) * (yy * s) - (xy * s) * (xy * s) > 0.0;
}

Frame Decompose(const Metric& m)
{
  const Eigensystem e = SymmetricEigen(m);
  Frame f;
  // The smallest eigenvalue belongs to the largest size: the long side e1.
  f.e1 = e.v1;
  f.e2 = e.v2;
  f.h1 = 1.0 / std::sqrt(e.l1);
  f.h2 = 1.0 / std::sqrt(e.l2);
  return f;
}

Metric Compose(const Frame& f)
{
  return FromEigen(1.0 / (f.h1 * f.h1), f.e1, 1.0 / (f.h2 * f.h2), f.e2);
}

Metric FromDirectionSizeAspect(Vec2 x2, double h, double a)
{
  // A direction far from unit length (1e-300 or 1e300 per component: its squares under- or
  // overflow) is first scaled by a power of two, exactly; others are used as they are.
  const double m = std::max(std::fabs(x2.x), std::fabs(x2.y));
  if (m > 0.0 && (m < 1e-150 || m > 1e150))
  {
    const int e = std::ilogb(m);
    x2 = { std::ldexp(x2.x, -e), std::ldexp(x2.y, -e) };
  }
  const double n = Norm(x2);
  Frame f;
  f.e2 = (1.0 / n) * x2;
  f.e1 = { f.e2.y, -f.e2.x };
  f.h2 = h;
  f.h1 = h * a;
  return Compose(f);
}

Metric Log(const Metric& m)
{
  const Eigensystem e = SymmetricEigen(m);
  return FromEigen(std::log(e.l1), e.v1, std::log(e.l2), e.v2);
}

Metric Exp(const Metric& m)
{
  const Eigensystem e = SymmetricEigen(m);
  return FromEigen(std::exp(e.l1), e.v1, std::exp(e.l2), e.v2);
}
}
