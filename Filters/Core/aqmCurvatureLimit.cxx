#include "aqmCurvatureLimit.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace aqm
{
namespace
{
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

/// A boundary vertex's limit: 1 / L_v (0: none) and the wall's direction there (the bisector of
/// its segments).
struct WallLimit
{
  double Inverse = 0.0;
  Vec2 Tangent;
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
    // The limit binds only where it is below the metric's largest size h1: within
    // (h1 - the smallest limit) / Growth of the wall (no farther than the domain's diagonal). The
    // smaller eigenvalue as det / larger, without the cancellation at high aspect ratios.
    const double half = 0.5 * (m.xx + m.yy), gap = 0.5 * (m.xx - m.yy);
    const double smallest = m.Det() / (half + std::sqrt(gap * gap + m.xy * m.xy));
    const double reach =
      std::min((1.0 / std::sqrt(smallest) - this->SmallestLimit) / this->Growth, this->Diagonal);
    if (!(reach > 0.0))
    {
      return m;
    }
    // Near the wall first (most queries), then as far as the limit reaches.
    Domain::BoundaryPoint b = this->Dom.Nearest(p, 0.125 * reach, false);
    if (b.Loop < 0)
    {
      b = this->Dom.Nearest(p, reach, false);
    }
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
    // at a vertex without a limit).
    const Loop& loop = this->Dom.GetLoops()[b.Loop];
    const Vec2 segment = Unit(loop[(b.Index + 1) % n] - loop[b.Index]);
    const Vec2 t = Unit((1.0 - b.T) * (from.Inverse > 0.0 ? from.Tangent : segment) +
      b.T * (to.Inverse > 0.0 ? to.Tangent : segment));
    const double add = 1.0 / (limit * limit) - m.Length2(t);
    if (add > 0.0)
    {
      m = m + Metric{ add * t.x * t.x, add * t.x * t.y, add * t.y * t.y };
    }
    return m;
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
  const auto& loops = domain.GetLoops();
  std::vector<std::vector<WallLimit>> limits(loops.size());
  double smallestLimit = 1e300;
  for (size_t l = 0; l < loops.size() && options.SagittaRatio > 0.0; ++l)
  {
    const Loop& loop = loops[l];
    const int n = static_cast<int>(loop.size());
    limits[l].assign(n, WallLimit());
    // Corners as the packing finds them: they are nodes.
    std::vector<char> corner(n, 0);
    for (int k : domain.Corners(static_cast<int>(l), options.FeatureAngle))
    {
      corner[k] = 1;
    }
    for (int k = 0; k < n; ++k)
    {
      const Vec2 u = loop[k] - loop[(k + n - 1) % n], v = loop[(k + 1) % n] - loop[k];
      // Either way round: the midpoint leaves the chord into the domain (convex walls) or out of
      // it (concave walls).
      const double turn = TurningAngle(u, v);
      if (corner[k] || !(turn > 0.0))
      {
        continue;
      }
      const Vec2 t = Unit(Unit(u) + Unit(v)), normal{ -t.y, t.x };
      const Metric m = base->At(loop[k]);
      const double along = 1.0 / m.Length(t), across = 1.0 / m.Length(normal);
      const double limit =
        LengthForSagitta(options.SagittaRatio * across, turn, 0.5 * (Norm(u) + Norm(v)));
      // Only where the limit binds at the wall: a vertex whose cells are short enough does not
      // start a gradation (which could bind off the wall where the metric's size grows faster).
      if (limit < along)
      {
        limits[l][k] = { 1.0 / limit, t };
        smallestLimit = std::min(smallestLimit, limit);
        ++found.LimitedVertices;
        found.SmallestRatio = std::min(found.SmallestRatio, limit / along);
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
  const double growth = std::max(options.Growth, 1e-3);
  return std::unique_ptr<MetricField>(
    new CurvatureLimitedField(domain, std::move(base), std::move(limits), growth, smallestLimit));
}
}
