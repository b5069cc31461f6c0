#include "aqmPredicates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#ifdef __FAST_MATH__
#error "aqmPredicates.cxx needs IEEE arithmetic rounded as written: build it without -ffast-math"
#endif

namespace aqm
{
namespace
{
// --- Error-free transformations and expansions -----------------------------------------------
// An expansion (Shewchuk 1997) is a sum of doubles, increasing in magnitude and non-overlapping,
// whose exact sum is the value; its sign is the sign of its last component (zero components are
// dropped, so the empty expansion is zero). Expansion<N> holds up to N components, N being the
// most that the operations below can give, so that the exact evaluations allocate nothing: with
// the std::vector expansions grown one component at a time of before, the exact incircle tests of
// a triangulation of near-cocircular nodes (a layer's lattice along an oblique wall) took 17 s of
// a 24,000-node triangulation.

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

template <int N>
struct Expansion
{
  double C[N];
  int Size = 0;

  void Push(double v)
  {
    if (v != 0.0)
    {
      this->C[this->Size++] = v;
    }
  }
};

/// h = e + f (Fast-Expansion-Sum with zero elimination): the components of both merged by
/// increasing magnitude, then summed from the smallest with TwoSum, each round-off error kept as a
/// component. h must not be e or f and must have room for ne + nf components; returns its size.
int Sum(const double* e, int ne, const double* f, int nf, double* h)
{
  int i = 0, j = 0, n = 0;
  while (i < ne || j < nf)
  {
    h[n++] = (j == nf || (i < ne && std::fabs(e[i]) < std::fabs(f[j]))) ? e[i++] : f[j++];
  }
  if (n < 2)
  {
    return n;
  }
  // In place: the k-th error is written at or before position k - 1, after g_k is read.
  double q = h[0];
  int size = 0;
  for (int k = 1; k < n; ++k)
  {
    double x, y;
    TwoSum(q, h[k], x, y);
    if (y != 0.0)
    {
      h[size++] = y;
    }
    q = x;
  }
  if (q != 0.0)
  {
    h[size++] = q;
  }
  return size;
}

/// h = e * b (Scale-Expansion with zero elimination); room for 2 ne components.
int Scale(const double* e, int ne, double b, double* h)
{
  if (ne == 0)
  {
    return 0;
  }
  int size = 0;
  double q, y;
  TwoProduct(e[0], b, q, y);
  if (y != 0.0)
  {
    h[size++] = y;
  }
  for (int i = 1; i < ne; ++i)
  {
    double p, pe, s;
    TwoProduct(e[i], b, p, pe);
    TwoSum(q, pe, s, y);
    if (y != 0.0)
    {
      h[size++] = y;
    }
    TwoSum(p, s, q, y);
    if (y != 0.0)
    {
      h[size++] = y;
    }
  }
  if (q != 0.0)
  {
    h[size++] = q;
  }
  return size;
}

template <int A, int B>
Expansion<A + B> operator+(const Expansion<A>& e, const Expansion<B>& f)
{
  Expansion<A + B> h;
  h.Size = Sum(e.C, e.Size, f.C, f.Size, h.C);
  return h;
}

template <int A>
Expansion<A> operator-(Expansion<A> e)
{
  for (int i = 0; i < e.Size; ++i)
  {
    e.C[i] = -e.C[i];
  }
  return e;
}

/// e * f: the sum over f's components of e scaled by each.
template <int A, int B>
Expansion<2 * A * B> operator*(const Expansion<A>& e, const Expansion<B>& f)
{
  Expansion<2 * A * B> h, spare;
  Expansion<2 * A> scaled;
  Expansion<2 *A*B>*acc = &h, *next = &spare;
  for (int j = 0; j < f.Size; ++j)
  {
    scaled.Size = Scale(e.C, e.Size, f.C[j], scaled.C);
    next->Size = Sum(acc->C, acc->Size, scaled.C, scaled.Size, next->C);
    std::swap(acc, next);
  }
  if (acc != &h)
  {
    std::copy(acc->C, acc->C + acc->Size, h.C);
    h.Size = acc->Size;
  }
  return h;
}

/// a - b exactly.
Expansion<2> Diff(double a, double b)
{
  double x, y;
  TwoSum(a, -b, x, y);
  Expansion<2> e;
  e.Push(y);
  e.Push(x);
  return e;
}

template <int N>
int Sign(const Expansion<N>& e)
{
  return e.Size == 0 ? 0 : (e.C[e.Size - 1] > 0.0 ? 1 : -1);
}

constexpr double Eps = std::numeric_limits<double>::epsilon() * 0.5; // unit round-off
// Forward error bounds of the plain evaluations (Shewchuk's ccwerrboundA and iccerrboundA).
constexpr double OrientBound = (3.0 + 16.0 * Eps) * Eps;
constexpr double InCircleBound = (10.0 + 96.0 * Eps) * Eps;

int OrientExact(Vec2 a, Vec2 b, Vec2 c)
{
  const Expansion<2> acx = Diff(a.x, c.x), bcy = Diff(b.y, c.y), acy = Diff(a.y, c.y),
                     bcx = Diff(b.x, c.x);
  return Sign(acx * bcy + -(acy * bcx));
}

int InCircleExact(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
  const Expansion<2> adx = Diff(a.x, d.x), ady = Diff(a.y, d.y);
  const Expansion<2> bdx = Diff(b.x, d.x), bdy = Diff(b.y, d.y);
  const Expansion<2> cdx = Diff(c.x, d.x), cdy = Diff(c.y, d.y);
  const auto alift = adx * adx + ady * ady;
  const auto blift = bdx * bdx + bdy * bdy;
  const auto clift = cdx * cdx + cdy * cdy;
  const auto bc = bdx * cdy + -(bdy * cdx);
  const auto ca = cdx * ady + -(cdy * adx);
  const auto ab = adx * bdy + -(ady * bdx);
  return Sign(alift * bc + blift * ca + clift * ab);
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
