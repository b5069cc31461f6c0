#include "aqmBoundaryCurves.h"

#include <algorithm>

namespace aqm
{
BoundaryCurves FindBoundaryCurves(const std::vector<Vec2>& points,
  const std::vector<BoundaryLoop>& loops, const Domain& domain, double featureAngle)
{
  const double tol = 1e-9 * Norm(domain.GetHi() - domain.GetLo());
  const auto& domainLoops = domain.GetLoops();
  std::vector<std::vector<int>> corners(domainLoops.size());
  for (size_t l = 0; l < domainLoops.size(); ++l)
  {
    corners[l] = domain.Corners(static_cast<int>(l), featureAngle);
  }
  // A node is at a corner when one end of the boundary segment nearest to it is a corner within
  // `tol`.
  auto atCorner = [&](Vec2 p)
  {
    const Domain::BoundaryPoint b = domain.Nearest(p, tol, false);
    if (b.Loop < 0)
    {
      return false;
    }
    const auto& loop = domainLoops[b.Loop];
    const auto& cs = corners[b.Loop];
    for (const int v : { b.Index, static_cast<int>((b.Index + 1) % loop.size()) })
    {
      if (Norm(p - loop[v]) <= tol && std::binary_search(cs.begin(), cs.end(), v))
      {
        return true;
      }
    }
    return false;
  };

  BoundaryCurves curves;
  curves.Curve.assign(points.size(), 0);
  for (const BoundaryLoop& loop : loops)
  {
    const std::vector<int>& nodes = loop.Nodes;
    const size_t n = nodes.size();
    // The loop's corner nodes; the first curve starts at the lowest.
    std::vector<size_t> at;
    for (size_t i = 0; i < n; ++i)
    {
      if (atCorner(points[nodes[i]]))
      {
        at.push_back(i);
      }
    }
    size_t start = at.empty() ? 0 : at.front();
    for (const size_t i : at)
    {
      const Vec2 p = points[nodes[i]], s = points[nodes[start]];
      if (p.y < s.y || (p.y == s.y && p.x < s.x))
      {
        start = i;
      }
    }
    int curve = ++curves.Count;
    for (size_t k = 0; k < n; ++k)
    {
      const size_t i = (start + k) % n;
      if (k > 0 && std::binary_search(at.begin(), at.end(), i))
      {
        curve = ++curves.Count;
      }
      curves.Curve[nodes[i]] = curve;
    }
  }
  return curves;
}
}
