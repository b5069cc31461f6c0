#include "aqmPredicates.h"

#include <cmath>
#include <limits>
#include <vector>

namespace aqm
{
namespace
{
// --- Error-free transformations and expansions -----------------------------------------------
// An expansion is a vector of doubles, increasing in magnitude, non-overlapping, whose exact sum is
// the value; its sign is the sign of its last non-zero component.
using Expansion = std::vector<double>;

inline void TwoSum(double a, double b, double& x, double& y)
{
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

inline void TwoProduct(double a, double b, double& x, double& y)
{
  x = a * b;
  y = std::fma(a, b, -x);
}

/// e + b (Shewchuk's Grow-Expansion), zero components dropped.
Expansion Grow(const Expansion& e, double b)
{
  Expansion h;
  h.reserve(e.size() + 1);
  double q = b;
  for (double ei : e)
  {
    double x, y;
    TwoSum(q, ei, x, y);
    if (y != 0.0)
    {
      h.push_back(y);
    }
    q = x;
  }
  if (q != 0.0 || h.empty())
  {
    h.push_back(q);
  }
  return h;
}

Expansion Add(const Expansion& e, const Expansion& f)
{
  Expansion h = e;
  for (double fi : f)
  {
    h = Grow(h, fi);
  }
  return h;
}

/// e * b (Scale-Expansion).
Expansion Scale(const Expansion& e, double b)
{
  Expansion h;
  for (double ei : e)
  {
    double p, pe;
    TwoProduct(ei, b, p, pe);
    h = Grow(h, pe);
    h = Grow(h, p);
  }
  return h;
}

Expansion Mul(const Expansion& e, const Expansion& f)
{
  Expansion h{ 0.0 };
  for (double fi : f)
  {
    h = Add(h, Scale(e, fi));
  }
  return h;
}

Expansion Diff(double a, double b)
{
  double x, y;
  TwoSum(a, -b, x, y);
  Expansion e;
  if (y != 0.0)
  {
    e.push_back(y);
  }
  e.push_back(x);
  return e;
}

Expansion Negate(Expansion e)
{
  for (double& v : e)
  {
    v = -v;
  }
  return e;
}

int Sign(const Expansion& e)
{
  for (auto it = e.rbegin(); it != e.rend(); ++it)
  {
    if (*it != 0.0)
    {
      return *it > 0.0 ? 1 : -1;
    }
  }
  return 0;
}

constexpr double Eps = std::numeric_limits<double>::epsilon() * 0.5; // unit round-off
// Forward error bounds of the plain evaluations (Shewchuk's ccwerrboundA and iccerrboundA).
constexpr double OrientBound = (3.0 + 16.0 * Eps) * Eps;
constexpr double InCircleBound = (10.0 + 96.0 * Eps) * Eps;

int OrientExact(Vec2 a, Vec2 b, Vec2 c)
{
  const Expansion acx = Diff(a.x, c.x), bcy = Diff(b.y, c.y), acy = Diff(a.y, c.y),
                  bcx = Diff(b.x, c.x);
  return Sign(Add(Mul(acx, bcy), Negate(Mul(acy, bcx))));
}

int InCircleExact(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
  const Expansion adx = Diff(a.x, d.x), ady = Diff(a.y, d.y);
  const Expansion bdx = Diff(b.x, d.x), bdy = Diff(b.y, d.y);
  const Expansion cdx = Diff(c.x, d.x), cdy = Diff(c.y, d.y);
  const Expansion alift = Add(Mul(adx, adx), Mul(ady, ady));
  const Expansion blift = Add(Mul(bdx, bdx), Mul(bdy, bdy));
  const Expansion clift = Add(Mul(cdx, cdx), Mul(cdy, cdy));
  const Expansion bc = Add(Mul(bdx, cdy), Negate(Mul(bdy, cdx)));
  const Expansion ca = Add(Mul(cdx, ady), Negate(Mul(cdy, adx)));
  const Expansion ab = Add(Mul(adx, bdy), Negate(Mul(ady, bdx)));
  return Sign(Add(Add(Mul(alift, bc), Mul(blift, ca)), Mul(clift, ab)));
}
}

int Orient2D(Vec2 a, Vec2 b, Vec2 c)
{
  const double l = (a.x - c.x) * (b.y - c.y);
  const double r = (a.y - c.y) * (b.x - c.x);
  const double det = l - r;
  const double bound = OrientBound * (std::fabs(l) + std::fabs(r));
  if (det > bound)
  {
    return 1;
  }
  if (-det > bound)
  {
    return -1;
  }
  return OrientExact(a, b, c);
}

int InCircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det =
    alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
    (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
    (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  const double bound = InCircleBound * permanent;
  if (det > bound)
  {
    return 1;
  }
  if (-det > bound)
  {
    return -1;
  }
  return InCircleExact(a, b, c, d);
}
}
