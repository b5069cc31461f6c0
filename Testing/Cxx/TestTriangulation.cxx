// Exact predicates and the constrained, metric Delaunay triangulation, on random and degenerate
// inputs: signs agree with exact integer arithmetic (128-bit integers for integer inputs, a
// big-integer evaluation of the doubles as dyadic rationals for near-degenerate real inputs, whose
// differences are not exact in double precision); every triangulation is valid
// (counter-clockwise, symmetric adjacency, constraints present, Delaunay where unconstrained);
// errors are named.
#include "Core/aqmError.h"
#include "Core/aqmPredicates.h"
#include "Core/aqmQuadConversion.h"
#include "Core/aqmTriangulation.h"
#include "aqmTest.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <stdexcept>
#include <vector>

using namespace aqm;

namespace
{
using I128 = __int128;
int Sign(I128 v)
{
  return v > 0 ? 1 : (v < 0 ? -1 : 0);
}

/// The orientation and incircle determinants from the other points' differences to the last, in
/// an exact number type (I128 for integer inputs, BigInt for doubles).
template <class N>
N OrientDet(const N& acx, const N& acy, const N& bcx, const N& bcy)
{
  return acx * bcy - acy * bcx;
}

template <class N>
N InCircleDet(const N& adx, const N& ady, const N& bdx, const N& bdy, const N& cdx, const N& cdy)
{
  return (adx * adx + ady * ady) * (bdx * cdy - bdy * cdx) +
    (bdx * bdx + bdy * bdy) * (cdx * ady - cdy * adx) +
    (cdx * cdx + cdy * cdy) * (adx * bdy - ady * bdx);
}

int OrientInt(const long long* a, const long long* b, const long long* c)
{
  return Sign(OrientDet<I128>(a[0] - c[0], a[1] - c[1], b[0] - c[0], b[1] - c[1]));
}

int InCircleInt(const long long* a, const long long* b, const long long* c, const long long* d)
{
  return Sign(InCircleDet<I128>(
    a[0] - d[0], a[1] - d[1], b[0] - d[0], b[1] - d[1], c[0] - d[0], c[1] - d[1]));
}

/// A signed integer of any size (magnitude in 32-bit limbs, least significant first): the exact
/// reference for the predicates on doubles, each read as its integer multiple of 2^-Shift.
struct BigInt
{
  static constexpr int Shift = 200; // doubles down to 2^-147 in magnitude are integers times 2^-200
  bool Negative = false;
  std::vector<uint32_t> L;

  static BigInt FromDouble(double v)
  {
    BigInt r;
    int e;
    const double f = std::frexp(std::fabs(v), &e);     // |v| = f 2^e, f in [0.5, 1)
    auto m = static_cast<uint64_t>(std::ldexp(f, 53)); // |v| = m 2^(e - 53), exactly
    const int bits = e - 53 + Shift;
    if (m == 0)
    {
      return r;
    }
    if (bits < 0)
    {
      throw std::runtime_error("BigInt::FromDouble: below 2^-147 in magnitude, not exact");
    }
    r.Negative = v < 0.0;
    r.L.assign(bits / 32 + 3, 0);
    const int limb = bits / 32, offset = bits % 32;
    const unsigned __int128 shifted = static_cast<unsigned __int128>(m) << offset;
    for (int k = 0; k < 3; ++k)
    {
      r.L[limb + k] = static_cast<uint32_t>(shifted >> (32 * k));
    }
    r.Trim();
    return r;
  }
  void Trim()
  {
    while (!this->L.empty() && this->L.back() == 0)
    {
      this->L.pop_back();
    }
    this->Negative = this->Negative && !this->L.empty();
  }
  static int CompareMagnitude(const BigInt& a, const BigInt& b)
  {
    if (a.L.size() != b.L.size())
    {
      return a.L.size() < b.L.size() ? -1 : 1;
    }
    for (size_t k = a.L.size(); k-- > 0;)
    {
      if (a.L[k] != b.L[k])
      {
        return a.L[k] < b.L[k] ? -1 : 1;
      }
    }
    return 0;
  }
  friend BigInt operator+(const BigInt& a, const BigInt& b)
  {
    BigInt r;
    if (a.Negative == b.Negative)
    {
      r.Negative = a.Negative;
      r.L.assign(std::max(a.L.size(), b.L.size()) + 1, 0);
      uint64_t carry = 0;
      for (size_t k = 0; k + 1 < r.L.size(); ++k)
      {
        carry += uint64_t(k < a.L.size() ? a.L[k] : 0) + (k < b.L.size() ? b.L[k] : 0);
        r.L[k] = static_cast<uint32_t>(carry);
        carry >>= 32;
      }
      r.L.back() = static_cast<uint32_t>(carry);
    }
    else
    {
      const bool aLarger = CompareMagnitude(a, b) >= 0;
      const BigInt& big = aLarger ? a : b;
      const BigInt& small = aLarger ? b : a;
      r.Negative = big.Negative;
      r.L.assign(big.L.size(), 0);
      int64_t borrow = 0;
      for (size_t k = 0; k < big.L.size(); ++k)
      {
        int64_t d = int64_t(big.L[k]) - (k < small.L.size() ? small.L[k] : 0) - borrow;
        borrow = d < 0;
        r.L[k] = static_cast<uint32_t>(d + (borrow << 32));
      }
    }
    r.Trim();
    return r;
  }
  friend BigInt operator-(const BigInt& a, BigInt b)
  {
    b.Negative = !b.Negative && !b.L.empty();
    return a + b;
  }
  friend BigInt operator*(const BigInt& a, const BigInt& b)
  {
    BigInt r;
    r.L.assign(a.L.size() + b.L.size() + 1, 0);
    for (size_t i = 0; i < a.L.size(); ++i)
    {
      uint64_t carry = 0;
      for (size_t j = 0; j < b.L.size(); ++j)
      {
        carry += uint64_t(a.L[i]) * b.L[j] + r.L[i + j];
        r.L[i + j] = static_cast<uint32_t>(carry);
        carry >>= 32;
      }
      for (size_t k = i + b.L.size(); carry; ++k)
      {
        carry += r.L[k];
        r.L[k] = static_cast<uint32_t>(carry);
        carry >>= 32;
      }
    }
    r.Negative = a.Negative != b.Negative;
    r.Trim();
    return r;
  }
  int Sign() const { return this->L.empty() ? 0 : (this->Negative ? -1 : 1); }
};

/// p - o exactly, each coordinate as a BigInt.
std::array<BigInt, 2> BigDiff(Vec2 p, Vec2 o)
{
  return { BigInt::FromDouble(p.x) - BigInt::FromDouble(o.x),
    BigInt::FromDouble(p.y) - BigInt::FromDouble(o.y) };
}

int OrientBig(Vec2 a, Vec2 b, Vec2 c)
{
  const auto ac = BigDiff(a, c), bc = BigDiff(b, c);
  return OrientDet(ac[0], ac[1], bc[0], bc[1]).Sign();
}

int InCircleBig(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
{
  const auto ad = BigDiff(a, d), bd = BigDiff(b, d), cd = BigDiff(c, d);
  return InCircleDet(ad[0], ad[1], bd[0], bd[1], cd[0], cd[1]).Sign();
}

/// Validity of a triangulation; `segments` must all be edges.
void CheckTriangulation(const std::vector<Vec2>& p, const Triangulation& t,
  const std::vector<std::array<int, 2>>& segments, const char* what, bool delaunay)
{
  const auto tris = t.Triangles();
  AQM_CHECK(!tris.empty(), what << ": triangles");
  std::map<std::pair<int, int>, int> edges;
  int nonDelaunay = 0;
  for (size_t i = 0; i < tris.size(); ++i)
  {
    const auto& tr = tris[i];
    AQM_CHECK(Orient2D(p[tr.V[0]], p[tr.V[1]], p[tr.V[2]]) > 0,
      what << ": triangle " << i << " counter-clockwise");
    for (int k = 0; k < 3; ++k)
    {
      const int a = tr.V[(k + 1) % 3], b = tr.V[(k + 2) % 3];
      ++edges[{ std::min(a, b), std::max(a, b) }];
      const int u = tr.N[k];
      if (u >= 0)
      {
        bool back = false;
        for (int l = 0; l < 3; ++l)
        {
          back = back || tris[u].N[l] == static_cast<int>(i);
        }
        AQM_CHECK(back, what << ": adjacency symmetric");
        if (delaunay && !tr.Constrained[k])
        {
          int d = -1;
          for (int v : tris[u].V)
          {
            if (v != a && v != b)
            {
              d = v;
            }
          }
          nonDelaunay += InCircle(p[tr.V[0]], p[tr.V[1]], p[tr.V[2]], p[d]) > 0;
        }
      }
    }
  }
  AQM_CHECK(nonDelaunay == 0,
    what << ": " << nonDelaunay << " unconstrained edges fail the empty-circle test");
  for (const auto& s : segments)
  {
    AQM_CHECK(edges.count({ std::min(s[0], s[1]), std::max(s[0], s[1]) }) == 1,
      what << ": segment " << s[0] << "-" << s[1] << " is an edge");
  }
  for (const auto& e : edges)
  {
    AQM_CHECK(e.second <= 2, what << ": edge used at most twice");
  }
}
}

int main()
{
  std::mt19937_64 rng(11);
  // Predicates against exact integer arithmetic, on near-degenerate integer configurations (the
  // plain floating-point evaluation is not exact there: products exceed 2^53).
  std::uniform_int_distribution<long long> big(-(1ll << 24), 1ll << 24), small(-3, 3);
  int wrongOrient = 0, wrongCircle = 0;
  for (int k = 0; k < 20000; ++k)
  {
    long long a[2] = { big(rng), big(rng) }, b[2] = { big(rng), big(rng) };
    // c near the line ab; d near the circle through a, b and a point e (via a nearby lattice point)
    const long long t = small(rng);
    long long c[2] = { a[0] + t * (b[0] - a[0]) + small(rng),
      a[1] + t * (b[1] - a[1]) + small(rng) };
    long long d[2] = { 2 * b[0] - a[0] + small(rng), 2 * b[1] - a[1] + small(rng) };
    auto v = [](const long long* q) { return Vec2{ double(q[0]), double(q[1]) }; };
    wrongOrient += Orient2D(v(a), v(b), v(c)) != OrientInt(a, b, c);
    if (OrientInt(a, b, c) > 0)
    {
      wrongCircle += InCircle(v(a), v(b), v(c), v(d)) != InCircleInt(a, b, c, d);
    }
  }
  AQM_CHECK(wrongOrient == 0, "orientation signs exact (" << wrongOrient << " wrong)");
  AQM_CHECK(wrongCircle == 0, "incircle signs exact (" << wrongCircle << " wrong)");
  // Near-degenerate real inputs, against the big-integer reference: the four corners of a
  // rectangle of aspect ratio up to 50 turned by a random angle and moved by a random offset (each
  // coordinate rounded: the plain evaluation cannot decide), as a layer's lattice along an oblique
  // wall gives the metric incircle test, and the triangle's vertices, one nudged by an ulp or two.
  {
    std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), offset(-3.0, 3.0),
      aspect(1.0, 50.0), scale(-20.0, 5.0);
    std::uniform_int_distribution<int> ulps(-2, 2);
    std::uniform_real_distribution<double> fraction(0.0, 1.0);
    int wrongOrientReal = 0, wrongCircleReal = 0, zeroCircles = 0, exactCases = 0;
    for (int k = 0; k < 20000; ++k)
    {
      const double s = std::ldexp(1.0, static_cast<int>(scale(rng))), t = angle(rng);
      const double w = s * aspect(rng), h = s;
      const Vec2 o{ offset(rng), offset(rng) }, e1{ std::cos(t), std::sin(t) },
        e2{ -std::sin(t), std::cos(t) };
      auto corner = [&](double u, double v) { return o + (u * w) * e1 + (v * h) * e2; };
      Vec2 q[4] = { corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1) };
      const int nudge = ulps(rng);
      for (int n = 0; n < std::abs(nudge); ++n)
      {
        q[3].x = std::nextafter(q[3].x, nudge > 0 ? 10.0 : -10.0);
      }
      const int wantCircle = InCircleBig(q[0], q[1], q[2], q[3]);
      wrongCircleReal += InCircle(q[0], q[1], q[2], q[3]) != wantCircle;
      zeroCircles += wantCircle == 0;
      // Nearly collinear: a point on the diagonal at a random fraction, rounded and nudged by an
      // ulp or two, and exactly collinear ones at a power-of-two fraction.
      Vec2 n = q[0] + fraction(rng) * (q[2] - q[0]);
      for (int j = 0; j < std::abs(nudge); ++j)
      {
        n.y = std::nextafter(n.y, nudge > 0 ? 10.0 : -10.0);
      }
      wrongOrientReal += Orient2D(q[0], q[2], n) != OrientBig(q[0], q[2], n);
      const Vec2 m{ q[0].x + 0.5 * (q[2].x - q[0].x), q[0].y + 0.5 * (q[2].y - q[0].y) };
      exactCases += OrientBig(q[0], q[2], m) == 0;
      wrongOrientReal += Orient2D(q[0], q[2], m) != OrientBig(q[0], q[2], m);
    }
    AQM_CHECK(wrongOrientReal == 0,
      "orientation signs exact on real inputs (" << wrongOrientReal << " wrong)");
    AQM_CHECK(wrongCircleReal == 0,
      "incircle signs exact on near-cocircular real inputs (" << wrongCircleReal << " wrong)");
    std::cout << "near-cocircular real inputs: " << zeroCircles << " of 20000 exactly cocircular, "
              << exactCases << " midpoints exactly collinear\n";
    AQM_CHECK(exactCases > 0, "some midpoints exactly collinear (" << exactCases << ")");
  }
  // Cocircular points: exactly zero.
  AQM_CHECK(InCircle({ 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }) == 0,
    "four corners of a square are cocircular");
  AQM_CHECK(Orient2D({ 0.1, 0.1 }, { 0.2, 0.2 }, { 0.3, 0.3 }) != 2, "orientation defined");

  // Random points in a square whose boundary is constrained.
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> p{ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  for (int k = 0; k < 2000; ++k)
  {
    p.push_back({ 0.001 + 0.998 * u(rng), 0.001 + 0.998 * u(rng) });
  }
  const std::vector<std::array<int, 2>> square{ { { 0, 1 } }, { { 1, 2 } }, { { 2, 3 } },
    { { 3, 0 } } };
  {
    Triangulation t(p, square);
    CheckTriangulation(p, t, square, "random points", true);
    AQM_CHECK(t.Triangles().size() == 2 * p.size() - 4 - 2, "Euler: 2n - h - 2 triangles");
  }
  // A grid: all points cocircular in fours, many on the boundary segments' lines.
  std::vector<Vec2> g;
  std::vector<std::array<int, 2>> frame;
  const int n = 20;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      g.push_back({ double(i), double(j) });
    }
  }
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int i = 0; i < n; ++i)
  {
    frame.push_back({ { id(i, 0), id(i + 1, 0) } });
    frame.push_back({ { id(n, i), id(n, i + 1) } });
    frame.push_back({ { id(i + 1, n), id(i, n) } });
    frame.push_back({ { id(0, i + 1), id(0, i) } });
  }
  {
    Triangulation t(g, frame);
    CheckTriangulation(g, t, frame, "grid", true);
    AQM_CHECK(t.Triangles().size() == 2u * n * n, "a grid of n^2 squares has 2 n^2 triangles");
    // A strongly anisotropic metric (long along x) flips the diagonals, and keeps the mesh valid.
    t.FlipToMetricDelaunay([](Vec2) { return FromDirectionSizeAspect({ 0, 1 }, 1.0, 4.0); });
    CheckTriangulation(g, t, frame, "grid after metric flips", false);
  }
  // A lattice of rectangles of aspect ratio 20 along an oblique wall, in its own metric: every
  // quad's four nodes are cocircular in the metric but for round-off, as in a wall's layer. The
  // flips converge, each edge removed at most once (the barycentre summed in the order of the
  // diagonal tested let one edge flip back and forth until the budget ran out: 16 flips per
  // half-edge, 115,264).
  {
    const double angle = 0.7, w = 0.05, h = 0.0025;
    const Vec2 e1{ std::cos(angle), std::sin(angle) }, e2{ -std::sin(angle), std::cos(angle) };
    const int nx = 20, ny = 60;
    std::vector<Vec2> lp;
    std::vector<std::array<int, 2>> border;
    auto lid = [&](int i, int j) { return j * (nx + 1) + i; };
    for (int j = 0; j <= ny; ++j)
    {
      for (int i = 0; i <= nx; ++i)
      {
        lp.push_back(Vec2{ 1.3, 0.7 } + (i * w) * e1 + (j * h * (1.0 + 0.01 * j)) * e2);
      }
    }
    for (int i = 0; i < nx; ++i)
    {
      border.push_back({ { lid(i, 0), lid(i + 1, 0) } });
      border.push_back({ { lid(i + 1, ny), lid(i, ny) } });
    }
    for (int j = 0; j < ny; ++j)
    {
      border.push_back({ { lid(nx, j), lid(nx, j + 1) } });
      border.push_back({ { lid(0, j + 1), lid(0, j) } });
    }
    Triangulation t(lp, border);
    const int flips = t.FlipToMetricDelaunay(
      [&](Vec2 x)
      {
        const double v = Dot(x - Vec2{ 1.3, 0.7 }, e2);
        return FromDirectionSizeAspect(
          e2, h * (1.0 + 0.02 * v / h), w / (h * (1.0 + 0.02 * v / h)));
      });
    CheckTriangulation(lp, t, border, "oblique layer lattice after metric flips", false);
    const int edges = 3 * nx * ny;
    AQM_CHECK(
      flips <= edges, "oblique layer lattice: the metric flips converge (" << flips << " flips)");
  }
  // A hole: a square ring; the inside of the inner square is not meshed.
  {
    std::vector<Vec2> q{ { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 }, { 1, 1 }, { 3, 1 }, { 3, 3 },
      { 1, 3 } };
    const std::vector<std::array<int, 2>> ring{ { { 0, 1 } }, { { 1, 2 } }, { { 2, 3 } },
      { { 3, 0 } }, { { 4, 5 } }, { { 5, 6 } }, { { 6, 7 } }, { { 7, 4 } } };
    Triangulation t(q, ring);
    CheckTriangulation(q, t, ring, "ring", false);
    AQM_CHECK(t.Triangles().size() == 8, "a square ring has 8 triangles");
  }
  // Errors, named.
  auto throws = [](std::vector<Vec2> pts, std::vector<std::array<int, 2>> segs, const char* word)
  {
    try
    {
      Triangulation t(pts, segs);
    }
    catch (const InputError& e)
    {
      return std::string(e.what()).find(word) != std::string::npos;
    }
    return false;
  };
  AQM_CHECK(throws({ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 1, 0 } }, {}, "coincide"), "coincident nodes");
  AQM_CHECK(throws({ { 0, 0 }, { 2, 0 }, { 2, 2 }, { 1, 0 } },
              { { { 0, 1 } }, { { 1, 2 } }, { { 2, 0 } } }, "passes through node 3"),
    "a segment through a node");
  // The split's centre: a boundary midpoint moved far inside (onto a boundary curving inwards)
  // makes the mean of the midpoints a non-convex sub-quad; the centre then comes from the region
  // where every sub-quad is strictly convex.
  {
    MixedMesh flat;
    flat.Points = { { 0, 0 }, { 4, 0 }, { 4, 1 }, { 0, 1 } };
    flat.Quads = { { { 0, 1, 2, 3 } } };
    const MixedMesh split = SplitToQuads(flat, { { { 0, 1 }, Vec2{ 2.0, 0.9 } } });
    int convex = 0;
    for (const auto& q : split.Quads)
    {
      bool ok = true;
      for (int j = 0; j < 4; ++j)
      {
        ok = ok &&
          Orient2D(split.Points[q[(j + 3) % 4]], split.Points[q[j]], split.Points[q[(j + 1) % 4]]) >
            0.0;
      }
      convex += ok;
    }
    AQM_CHECK(split.Quads.size() == 4 && convex == 4,
      "split with an inward boundary midpoint: " << convex << " of 4 quads strictly convex");
  }
  return aqmtest::Finish("TestTriangulation");
}
