#include "aqmCurvatureLimit.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace aqm
{
namespace
{
/// Corners whose walls turn around the domain by more than this (radians; 100 degrees) are limited
/// like curved walls (see the header).
constexpr double SharpCornerTurn = 100.0 * M_PI / 180.0;
/// Right-angled corners that the domain wraps around (turning by this much up to SharpCornerTurn)
/// are limited too where a layer's cells could not wrap around them (LayerWraps), WrapRings of the
/// corner's cell heights out.
constexpr double RightCornerTurn = 60.0 * M_PI / 180.0;
constexpr double WrapRings = 4.0;
/// Oblique corners that the domain wraps around (turning by this much up to RightCornerTurn, a
/// ramp's top corner) are limited where the layer's cells there are even longer against the arc:
/// ObliqueWrapFactor times the right angles' threshold (see the header).
constexpr double ObliqueCornerTurn = 30.0 * M_PI / 180.0;
constexpr double ObliqueWrapFactor = 4.0;
/// 2^(1/4): the boundary's cells are at most this many times the metric's size apart
/// (SpacingAlong).
constexpr double FourthRootOfTwo = 1.189207115002721;

Vec2 Unit(Vec2 v)
{
  const double n = Norm(v);
  return n > 0.0 ? (1.0 / n) * v : Vec2{ 1.0, 0.0 };
}

/// The final quads' length along the wall whose quad-dominant edge (two quads) leaves the wall by
/// `sagitta` at a vertex turning by `theta` between segments of mean length `l` (see the header).
double LengthForSagitta(double sagitta, double theta, double l)
{
  const double kink = 2.0 * sagitta / theta;
  return kink <= l ? kink : std::sqrt(2.0 * sagitta * l / theta);
}

/// How far apart the boundary's cells are along the wall's direction t where the metric is m: a
/// unit apart in SpacingLength (aqmMetric.h), between 1 and 2^(1/4) times the metric's size
/// along t.
double SpacingAlong(const Metric& m, Vec2 t)
{
  return 1.0 / SpacingLength(m, Decompose(m), t);
}

/// SpacingAlong's inverse to the fourth power, in closed form: with m's eigenvalues l1 >= l2 and
/// c = (t.m t - l2) / (l1 - l2) the squared cosine of t with l1's eigenvector, the unit
/// coordinates are u_i^2 = c_i l_i, so it is (c l1)^2 + ((1 - c) l2)^2; where m is isotropic
/// (Frame::Isotropic), (t.m t)^2.
double WallLength4(const Metric& m, Vec2 t)
{
  const double half = 0.5 * (m.xx + m.yy), gap = 0.5 * (m.xx - m.yy);
  const double root = std::sqrt(gap * gap + m.xy * m.xy);
  const double l1 = half + root, l2 = m.Det() / l1;
  constexpr double tolerance = (1.0 + IsotropyTolerance) * (1.0 + IsotropyTolerance);
  if (!(l1 > l2 * tolerance))
  {
    const double l = m.Length2(t);
    return l * l;
  }
  const double c = std::min(1.0, std::max(0.0, (m.Length2(t) - l2) / (l1 - l2)));
  const double a = c * l1, b = (1.0 - c) * l2;
  return a * a + b * b;
}

/// The wall's direction at a vertex between segments u and v (up to sign): the bisector of the
/// two, computed from their sum where the turn is small and from their difference past a right
/// angle, where the sum vanishes (a cusp).
Vec2 WallDirection(Vec2 u, Vec2 v, double turn)
{
  if (turn <= 0.5 * M_PI)
  {
    return Unit(Unit(u) + Unit(v));
  }
  const Vec2 w = Unit(v) - Unit(u);
  return Unit(Vec2{ -w.y, w.x });
}

/// Whether the cells around a corner that the domain wraps around (segments u in and v out) are
/// too long to: at distance r from it along the bisector into the domain, the metric spaces the
/// cells across the bisector farther apart than the arc of the corner's turn there (turn * r), as
/// a wall's layer does, whose cells along the wall are many times its height. A right-angled
/// corner of cells about as long as high needs no limit (two walls' first cells and one quad cover
/// it). `factor` scales the arc (1 for right angles, ObliqueWrapFactor below them).
bool LayerWraps(const MetricField& base, Vec2 corner, Vec2 u, Vec2 v, bool domainLeft, double turn,
  double r, double factor)
{
  const Vec2 nu = Unit(Vec2{ -u.y, u.x }), nv = Unit(Vec2{ -v.y, v.x });
  const Vec2 into = Unit(domainLeft ? nu + nv : -1.0 * (nu + nv));
  const Vec2 across{ -into.y, into.x };
  return SpacingAlong(base.At(corner + r * into), across) > factor * turn * r;
}

/// A boundary vertex's limit: 1 / L_v (0: none) and the wall's direction there (the bisector of
/// its segments).
struct WallLimit
{
  double Inverse = 0.0;
  Vec2 Tangent;
  bool Sharp = false; ///< a sharp corner (see the header)
};

class CurvatureLimitedField : public MetricField
{
public:
  CurvatureLimitedField(const Domain& domain, std::unique_ptr<MetricField> base,
    std::vector<std::vector<WallLimit>> limits, double growth, double smallestLimit)
    : Dom(domain)
    , Base(std::move(base))
    , Limits(std::move(limits))
    , Growth(growth)
    , SmallestLimit(smallestLimit)
    , Diagonal(Norm(domain.GetHi() - domain.GetLo()))
  {
  }

  Metric At(Vec2 p) const override
  {
    Metric m = this->Base->At(p);
    // The limit binds only where it is below the cells' largest spacing, 2^(1/4) h1 (h1 the
    // metric's largest size; SpacingAlong): within (that - the smallest limit) / Growth of the
    // wall (no farther than the domain's diagonal). The smaller eigenvalue as det / larger,
    // without the cancellation at high aspect ratios.
    const double half = 0.5 * (m.xx + m.yy), gap = 0.5 * (m.xx - m.yy);
    const double smallest = m.Det() / (half + std::sqrt(gap * gap + m.xy * m.xy));
    const double reach = std::min(
      (FourthRootOfTwo / std::sqrt(smallest) - this->SmallestLimit) / this->Growth, this->Diagonal);
    if (!(reach > 0.0))
    {
      return m;
    }
    // The nearest wall point as far as the limit reaches (the search stops at the rings of
    // cells that hold it, however far `reach` is; it was asked within an eighth of it first when
    // it scanned every cell within its margin).
    // (Nearest takes a margin of 1e300 or more as no margin.)
    const Domain::BoundaryPoint b = this->Dom.Nearest(p, std::min(reach, 1e299), false);
    if (b.Loop < 0)
    {
      return m;
    }
    const std::vector<WallLimit>& limits = this->Limits[b.Loop];
    const size_t n = limits.size();
    const WallLimit& from = limits[b.Index];
    const WallLimit& to = limits[(b.Index + 1) % n];
    const double inverse = (1.0 - b.T) * from.Inverse + b.T * to.Inverse;
    if (!(inverse > 0.0))
    {
      return m;
    }
    const double limit = 1.0 / inverse + this->Growth * b.Distance;
    // The wall's direction, from one vertex's bisector to the next (the segment's own direction
    // at a vertex without a limit, or at a sharp corner, whose bisector is no wall's direction).
    // Where the nearest boundary point is a sharp corner itself, the cells wrap around it: the
    // direction is across the one from the corner.
    const Loop& loop = this->Dom.GetLoops()[b.Loop];
    const Vec2 segment = Unit(loop[(b.Index + 1) % n] - loop[b.Index]);
    Vec2 t = Unit((1.0 - b.T) * (from.Inverse > 0.0 && !from.Sharp ? from.Tangent : segment) +
      b.T * (to.Inverse > 0.0 && !to.Sharp ? to.Tangent : segment));
    if ((from.Sharp && b.T <= 0.0) || (to.Sharp && b.T >= 1.0))
    {
      const Vec2 r = p - loop[b.T <= 0.0 ? b.Index : (b.Index + 1) % n];
      if (Norm(r) > 0.0)
      {
        t = Unit(Vec2{ -r.y, r.x });
      }
    }
    return AlongWall(m, t, limit);
  }

  /// M + a t t^T with the smallest a >= 0 that spaces the boundary's cells at most `limit` apart
  /// along t (SpacingAlong; rarely a larger one, see the header). The L^4 length is at most the
  /// metric length and at least 2^(-1/4) of it, so a lies between the a that makes the metric
  /// length 1 / limit (enough where t is an axis of the result) and the one that makes it 2^(1/4) /
  /// limit; the Illinois variant of regula falsi between them (a few steps), keeping the end that
  /// suffices.
  static Metric AlongWall(const Metric& m, Vec2 t, double limit)
  {
    const double need = 1.0 / limit, need4 = need * need * need * need;
    auto with = [&](double a) { return m + Metric{ a * t.x * t.x, a * t.x * t.y, a * t.y * t.y }; };
    auto excess = [&](double a) { return WallLength4(with(a), t) - need4; };
    const double now = m.Length2(t);
    double lo = std::max(0.0, need * need - now), glo = excess(lo);
    if (glo >= 0.0)
    {
      return lo > 0.0 ? with(lo) : m;
    }
    const double twice = std::sqrt(2.0) * need * need - now;
    double hi = std::max(lo, twice * (1.0 + 1e-9)), ghi = excess(hi);
    for (int k = 0, side = 0; k < 100 && ghi > 0.0 && hi - lo > 1e-13 * hi; ++k)
    {
      double c = (lo * ghi - hi * glo) / (ghi - glo);
      if (!(c > lo && c < hi))
      {
        c = 0.5 * (lo + hi);
      }
      const double gc = excess(c);
      if (gc >= 0.0)
      {
        hi = c, ghi = gc;
        glo *= side == 1 ? 0.5 : 1.0;
        side = 1;
      }
      else
      {
        lo = c, glo = gc;
        ghi *= side == -1 ? 0.5 : 1.0;
        side = -1;
      }
    }
    return with(hi);
  }

private:
  const Domain& Dom;
  std::unique_ptr<MetricField> Base;
  std::vector<std::vector<WallLimit>> Limits; ///< per loop and vertex
  double Growth;
  double SmallestLimit; ///< the smallest L_v
  double Diagonal;      ///< of the domain's bounding box: no point is farther from the boundary
};
}

std::unique_ptr<MetricField> LimitBoundaryCurvature(const Domain& domain,
  std::unique_ptr<MetricField> base, const CurvatureLimitOptions& options,
  CurvatureLimitReport* report)
{
  CurvatureLimitReport found;
  found.SagittaRatio = options.SagittaRatio;
  const auto& loops = domain.GetLoops();
  std::vector<std::vector<WallLimit>> limits(loops.size());
  double smallestLimit = 1e300;
  const double growth = std::max(options.Growth, 1e-3);
  for (size_t l = 0; l < loops.size() && options.SagittaRatio > 0.0; ++l)
  {
    const Loop& loop = loops[l];
    const int n = static_cast<int>(loop.size());
    limits[l].assign(n, WallLimit());
    const bool domainLeft = domain.DomainOnLeft(static_cast<int>(l));
    // Corners as the packing finds them: they are nodes.
    std::vector<char> corner(n, 0);
    for (int k : domain.Corners(static_cast<int>(l), options.FeatureAngle))
    {
      corner[k] = 1;
    }
    // A vertex's segments in and out, their turning angle and the wall's direction there.
    struct Vertex
    {
      Vec2 u, v;
      double turn;
      Vec2 t;
    };
    auto vertex = [&](int k)
    {
      const Vec2 u = loop[k] - loop[(k + n - 1) % n], v = loop[(k + 1) % n] - loop[k];
      const double turn = TurningAngle(u, v);
      return Vertex{ u, v, turn, WallDirection(u, v, turn) };
    };
    for (int k = 0; k < n; ++k)
    {
      // Either way round: the midpoint leaves the chord into the domain (convex walls) or out of
      // it (concave walls).
      const auto [u, v, turn, t] = vertex(k);
      if (!(turn > 0.0))
      {
        continue;
      }
      const Vec2 normal{ -t.y, t.x };
      const Metric m = base->At(loop[k]);
      const double along = SpacingAlong(m, t), across = 1.0 / m.Length(normal);
      const bool wrapped = domainLeft ? Cross(u, v) < 0.0 : Cross(u, v) > 0.0;
      const bool sharp = wrapped &&
        (turn > SharpCornerTurn ||
          (turn >= ObliqueCornerTurn && corner[k] &&
            LayerWraps(*base, loop[k], u, v, domainLeft, turn, WrapRings * across,
              turn >= RightCornerTurn ? 1.0 : ObliqueWrapFactor)));
      if (corner[k] && !sharp)
      {
        continue;
      }
      const double limit =
        LengthForSagitta(options.SagittaRatio * across, turn, 0.5 * (Norm(u) + Norm(v)));
      // Only where the limit binds at the wall: a vertex whose cells are short enough does not
      // start a gradation (which could bind off the wall where the metric's size grows faster).
      if (limit < along)
      {
        limits[l][k] = { 1.0 / limit, t, corner[k] != 0 };
        smallestLimit = std::min(smallestLimit, limit);
        ++found.LimitedVertices;
        found.SmallestRatio = std::min(found.SmallestRatio, limit / along);
      }
    }
    // A sharp corner's limit grades along its walls too, at the growth rate, as far as it binds:
    // it is far below its neighbours' (none, on straight walls), and cells the metric's length at
    // the wall next to the corner's fan made slivers there.
    for (int c = 0; c < n; ++c)
    {
      if (!limits[l][c].Sharp)
      {
        continue;
      }
      for (const int step : { 1, n - 1 })
      {
        double arc = 0.0;
        for (int j = c, next = (c + step) % n; next != c && !corner[next];
             j = next, next = (next + step) % n)
        {
          arc += Norm(loop[next] - loop[j]);
          const double limit = 1.0 / limits[l][c].Inverse + growth * arc;
          const Vec2 t = vertex(next).t;
          const double along = SpacingAlong(base->At(loop[next]), t);
          if (!(limit < along))
          {
            break;
          }
          WallLimit& w = limits[l][next];
          if (w.Inverse == 0.0)
          {
            ++found.LimitedVertices;
          }
          if (1.0 / limit > w.Inverse)
          {
            w = { 1.0 / limit, t, false };
            found.SmallestRatio = std::min(found.SmallestRatio, limit / along);
          }
        }
      }
    }
  }
  if (report)
  {
    *report = found;
  }
  if (found.LimitedVertices == 0)
  {
    return base;
  }
  return std::unique_ptr<MetricField>(
    new CurvatureLimitedField(domain, std::move(base), std::move(limits), growth, smallestLimit));
}
}
