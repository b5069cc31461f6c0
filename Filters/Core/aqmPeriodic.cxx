#include "aqmPeriodic.h"

#include "aqmError.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace aqm
{
namespace
{
using Piece = ChainRange;

/// The chains of `domain`'s loops between consecutive corners (loops with two corners or more).
std::vector<Piece> OpenChains(const Domain& domain, double featureAngleDeg)
{
  std::vector<Piece> pieces;
  const auto& loops = domain.GetLoops();
  for (size_t l = 0; l < loops.size(); ++l)
  {
    const int n = static_cast<int>(loops[l].size());
    const std::vector<int> corners = domain.Corners(static_cast<int>(l), featureAngleDeg);
    for (size_t c = 0; corners.size() >= 2 && c < corners.size(); ++c)
    {
      const int first = corners[c], last = corners[(c + 1) % corners.size()];
      pieces.push_back({ static_cast<int>(l), first, ((last - first) % n + n) % n });
    }
  }
  return pieces;
}

Vec2 PointOf(const Domain& domain, const Piece& p, int k)
{
  const Loop& loop = domain.GetLoops()[p.Loop];
  return loop[(p.First + k) % loop.size()];
}

std::string Describe(const Domain& domain, const Piece& p, const std::function<Vec2(Vec2)>& toWorld)
{
  Vec2 a = toWorld(PointOf(domain, p, 0)), b = toWorld(PointOf(domain, p, p.Count));
  // Rounding's traces of the internal coordinates (1e-14 for 0) shown as 0.
  const double scale = std::max({ std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y) });
  for (double* v : { &a.x, &a.y, &b.x, &b.y })
  {
    *v = std::fabs(*v) <= 1e-12 * scale ? 0.0 : *v;
  }
  std::ostringstream s;
  s << "the boundary from (" << a.x << ", " << a.y << ") to (" << b.x << ", " << b.y << ")";
  return s.str();
}

/// Whether chain b of domain `db` is chain a of domain `da` moved by m, point for point, in the
/// opposite order (`reversed`) or the same, within tol.
bool Matches(const Domain& da, const Piece& a, const Domain& db, const Piece& b, const Motion& m,
  bool reversed, double tol)
{
  if (a.Count != b.Count)
  {
    return false;
  }
  for (int k = 0; k <= a.Count; ++k)
  {
    if (Norm(PointOf(db, b, k) - m(PointOf(da, a, reversed ? a.Count - k : k))) > tol)
    {
      return false;
    }
  }
  return true;
}

/// The points of a domain's chain.
Loop ChainPoints(const Domain& domain, const Piece& p)
{
  Loop points;
  for (int k = 0; k <= p.Count; ++k)
  {
    points.push_back(PointOf(domain, p, k));
  }
  return points;
}

/// The periodic image `image` with its source, chain `source` of domain `ds` (its points).
PeriodicChain Link(
  const Piece& image, const Domain& ds, const Piece& source, bool reversed, const Motion& m)
{
  PeriodicChain c;
  c.Image = image;
  c.Source = ChainPoints(ds, source);
  c.Reversed = reversed;
  c.Map = m;
  return c;
}

/// Whether p lies on the polyline `line` within tol.
bool OnLine(Vec2 p, const Loop& line, double tol)
{
  for (size_t k = 0; k + 1 < line.size(); ++k)
  {
    if (DistanceToSegment(p, line[k], line[k + 1]) <= tol)
    {
      return true;
    }
  }
  return false;
}
}

PeriodicSet FindPeriodicChains(const Domain& domain, const std::vector<Motion>& motions,
  double featureAngleDeg, const std::vector<std::string>& names,
  const std::function<Vec2(Vec2)>& toWorld)
{
  const double tol = PeriodicTolerance * Norm(domain.GetHi() - domain.GetLo());
  const std::vector<Piece> pieces = OpenChains(domain, featureAngleDeg);
  std::vector<int> imageOf(pieces.size(), -1);
  std::vector<char> isSource(pieces.size(), 0);
  PeriodicSet chains;
  auto name = [&](size_t s) { return s < names.size() ? names[s] : std::to_string(s + 1); };
  const Vec2 lo = domain.GetLo(), hi = domain.GetHi();
  for (size_t s = 0; s < motions.size(); ++s)
  {
    const Motion& t = motions[s];
    // The identity, to the tolerance, on the domain's bounding box.
    double moves = 0.0;
    for (const Vec2 corner : { lo, hi, Vec2{ lo.x, hi.y }, Vec2{ hi.x, lo.y } })
    {
      moves = std::max(moves, Norm(t(corner) - corner));
    }
    if (!std::isfinite(t.C) || !std::isfinite(t.S) || !std::isfinite(t.T.x) ||
      !std::isfinite(t.T.y) || !(moves > tol))
    {
      throw InputError("the periodic " + name(s) +
        " is not finite or moves the domain by less than 1e-7 of its extent");
    }
    int matched = 0;
    for (size_t a = 0; a < pieces.size(); ++a)
    {
      for (size_t b = 0; b < pieces.size(); ++b)
      {
        const Piece &pa = pieces[a], &pb = pieces[b];
        const bool reversed = a != b && Matches(domain, pa, domain, pb, t, true, tol);
        if (a == b || (!reversed && !Matches(domain, pa, domain, pb, t, false, tol)))
        {
          continue;
        }
        if (imageOf[b] >= 0)
        {
          throw InputError(Describe(domain, pb, toWorld) +
            " is the periodic image of two boundary curves (the " +
            name(static_cast<size_t>(imageOf[b])) + " and " + name(s) + ")");
        }
        imageOf[b] = static_cast<int>(s);
        isSource[a] = 1;
        chains.Images.push_back(Link(pb, domain, pa, reversed, t));
        chains.Sources.push_back(pa);
        ++matched;
      }
    }
    if (matched == 0)
    {
      throw InputError("no boundary curve is another moved by the periodic " + name(s) +
        " (the curves run between the boundary's corners, its vertices turning by "
        "more than the feature angle; their points must match one for one)");
    }
  }
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    if (imageOf[p] >= 0 && isSource[p])
    {
      throw InputError(Describe(domain, pieces[p], toWorld) +
        " is both a periodic image and the source of another");
    }
  }
  return chains;
}

std::vector<PeriodicSet> RegionPeriodicSets(const std::vector<Domain>& regions, const Domain& whole,
  double featureAngleDeg, const std::function<Vec2(Vec2)>& toWorld)
{
  std::vector<PeriodicSet> sets(regions.size());
  const double tol = PeriodicTolerance * Norm(whole.GetHi() - whole.GetLo());
  std::vector<std::vector<Piece>> chains;
  for (const Domain& r : regions)
  {
    chains.push_back(OpenChains(r, featureAngleDeg));
  }
  for (const PeriodicChain& w : whole.GetPeriodic())
  {
    const Loop line = ChainPoints(whole, w.Image);
    for (size_t r = 0; r < regions.size(); ++r)
    {
      for (const Piece& c : chains[r])
      {
        // On the whole domain's image: every point on it, and its segments on the boundary.
        const Loop points = ChainPoints(regions[r], c);
        if (regions[r].Neighbour(c.Loop, c.First) >= 0 ||
          !std::all_of(points.begin(), points.end(), [&](Vec2 p) { return OnLine(p, line, tol); }))
        {
          continue;
        }
        bool found = false;
        for (size_t s = 0; s < regions.size() && !found; ++s)
        {
          for (const Piece& d : chains[s])
          {
            const bool reversed = Matches(regions[s], d, regions[r], c, w.Map, true, tol);
            if (reversed || Matches(regions[s], d, regions[r], c, w.Map, false, tol))
            {
              sets[r].Images.push_back(Link(c, regions[s], d, reversed, w.Map));
              sets[s].Sources.push_back(d);
              found = true;
              break;
            }
          }
        }
        if (!found)
        {
          throw InputError(Describe(regions[r], c, toWorld) +
            " is on a periodic boundary, but no region's boundary runs where it is moved back: "
            "the regions must meet the periodic boundaries at the same places on both sides");
        }
      }
    }
  }
  return sets;
}

std::vector<int> PeriodicSources(
  const Domain& domain, const std::vector<Vec2>& points, const std::function<Vec2(Vec2)>& toWorld)
{
  std::vector<int> source(points.size(), -1);
  const auto& chains = domain.GetPeriodic();
  if (chains.empty())
  {
    return source;
  }
  // A point is on the boundary within the validity check's 1e-9 of the extent (the mesh's
  // boundary nodes lie on it to rounding; a node of a thin layer near it does not); its partner
  // within PeriodicTolerance, as far as an image's points may be from its moved source's.
  const double extent = Norm(domain.GetHi() - domain.GetLo());
  const double on = 1e-9 * extent, tol = PeriodicTolerance * extent;
  // The points on the boundary, by x.
  std::vector<int> onBoundary;
  for (size_t p = 0; p < points.size(); ++p)
  {
    if (domain.Nearest(points[p], on, false).Loop >= 0)
    {
      onBoundary.push_back(static_cast<int>(p));
    }
  }
  std::sort(onBoundary.begin(), onBoundary.end(),
    [&](int a, int b)
    { return points[a].x < points[b].x || (points[a].x == points[b].x && a < b); });
  // The boundary points on the polyline `line`.
  auto onLine = [&](const Loop& line)
  {
    std::vector<int> found;
    for (const int p : onBoundary)
    {
      if (OnLine(points[p], line, on))
      {
        found.push_back(p);
      }
    }
    return found;
  };
  auto describe = [&](Vec2 p)
  {
    p = toWorld(p);
    std::ostringstream s;
    s << "(" << p.x << ", " << p.y << ")";
    return s.str();
  };
  for (const PeriodicChain& c : chains)
  {
    const std::vector<int> image = onLine(ChainPoints(domain, c.Image));
    std::vector<int> sources = onLine(c.Source);
    std::sort(sources.begin(), sources.end());
    std::vector<int> found;
    for (const int p : image)
    {
      const Vec2 want = c.Map.Inverse(points[p]);
      auto it = std::lower_bound(onBoundary.begin(), onBoundary.end(), want.x - tol,
        [&](int a, double x) { return points[a].x < x; });
      int best = -1;
      for (; it != onBoundary.end() && points[*it].x <= want.x + tol; ++it)
      {
        if (Norm(points[*it] - want) <= tol &&
          std::binary_search(sources.begin(), sources.end(), *it))
        {
          best = *it;
          break;
        }
      }
      if (best < 0)
      {
        throw InputError("the periodic boundary's point " + describe(points[p]) +
          " has no partner at " + describe(want));
      }
      if (source[p] < 0)
      {
        source[p] = best;
      }
      found.push_back(best);
    }
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    if (found.size() != sources.size() || found.size() != image.size())
    {
      throw InputError("a periodic boundary has " + std::to_string(image.size()) +
        " points and its source " + std::to_string(sources.size()) + ", " +
        std::to_string(found.size()) + " of them paired");
    }
  }
  // A point on two images (a corner of a cell periodic both ways) takes the source of its
  // source, down to a point that is no image: every image point names its one master.
  for (size_t p = 0; p < source.size(); ++p)
  {
    for (int step = 0; source[p] >= 0 && source[source[p]] >= 0; ++step)
    {
      if (step == static_cast<int>(chains.size()))
      {
        throw InputError("the periodic boundaries map a point onto itself");
      }
      source[p] = source[source[p]];
    }
  }
  return source;
}
}
