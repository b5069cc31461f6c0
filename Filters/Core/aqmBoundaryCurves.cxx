#include "aqmBoundaryCurves.h"

#include <algorithm>

namespace aqm
{
BoundaryCurves FindBoundaryCurves(const std::vector<Vec2>& points,
  const std::vector<BoundaryLoop>& loops, const Domain& domain, double cornerAngle)
{
  // Each corner of the domain marks the boundary node nearest to it, within 1e-9 of the domain's
  // extent (the validity check's tolerance): one node per corner, found among the nodes sorted
  // by x.
  const double tol = 1e-9 * Norm(domain.GetHi() - domain.GetLo());
  std::vector<int> byX;
  for (const BoundaryLoop& loop : loops)
  {
    byX.insert(byX.end(), loop.Nodes.begin(), loop.Nodes.end());
  }
  std::sort(byX.begin(), byX.end(),
    [&](int a, int b)
    { return points[a].x < points[b].x || (points[a].x == points[b].x && a < b); });
  std::vector<char> isCorner(points.size(), 0);
  const auto& domainLoops = domain.GetLoops();
  for (size_t l = 0; l < domainLoops.size(); ++l)
  {
    for (const int v : domain.Corners(static_cast<int>(l), cornerAngle))
    {
      const Vec2 c = domainLoops[l][v];
      auto it = std::lower_bound(
        byX.begin(), byX.end(), c.x - tol, [&](int a, double x) { return points[a].x < x; });
      int nearest = -1;
      double best = tol;
      for (; it != byX.end() && points[*it].x <= c.x + tol; ++it)
      {
        const double d = Norm(points[*it] - c);
        if (d <= best)
        {
          best = d;
          nearest = *it;
        }
      }
      if (nearest >= 0)
      {
        isCorner[nearest] = 1;
      }
    }
  }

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
      if (isCorner[nodes[i]])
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
