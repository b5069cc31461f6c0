#include "aqmMetric.h"

#include <Eigen/Eigenvalues>

namespace aqm
{
namespace
{
struct Eig
{
  double l1, l2; // l1 <= l2
  Vec2 v1, v2;   // unit eigenvectors, v2 = v1 rotated by +90 degrees
};

Eig SymmetricEigen(const Metric& m)
{
  Eigen::Matrix2d a;
  a << m.xx, m.xy, m.xy, m.yy;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver;
  solver.computeDirect(a);
  const Eigen::Vector2d& l = solver.eigenvalues(); // increasing
  const Eigen::Matrix2d& v = solver.eigenvectors();
  Eig e;
  e.l1 = l(0);
  e.l2 = l(1);
  e.v1 = { v(0, 0), v(1, 0) };
  const double n = Norm(e.v1);
  e.v1 = (1.0 / n) * e.v1;
  e.v2 = { -e.v1.y, e.v1.x };
  return e;
}

Metric FromEigen(double l1, Vec2 v1, double l2, Vec2 v2)
{
  return { l1 * v1.x * v1.x + l2 * v2.x * v2.x, l1 * v1.x * v1.y + l2 * v2.x * v2.y,
    l1 * v1.y * v1.y + l2 * v2.y * v2.y };
}
}

bool Metric::IsSPD() const
{
  return std::isfinite(xx) && std::isfinite(xy) && std::isfinite(yy) && xx > 0.0 && yy > 0.0 &&
    Det() > 0.0;
}

Frame Decompose(const Metric& m)
{
  const Eig e = SymmetricEigen(m);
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
  const Eig e = SymmetricEigen(m);
  return FromEigen(std::log(e.l1), e.v1, std::log(e.l2), e.v2);
}

Metric Exp(const Metric& m)
{
  const Eig e = SymmetricEigen(m);
  return FromEigen(std::exp(e.l1), e.v1, std::exp(e.l2), e.v2);
}
}
