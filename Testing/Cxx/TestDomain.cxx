// Unit tests of the domain: inside test against brute force, area, corners, invalid loops.
#include "Core/aqmDomain.h"
#include "Core/aqmError.h"
#include "aqmTest.h"

#include <cmath>
#include <random>

using namespace aqm;

namespace
{
Loop Circle(Vec2 c, double r, int n, bool ccw)
{
  Loop l;
  for (int k = 0; k < n; ++k)
  {
    const double a = (ccw ? 1 : -1) * 2 * M_PI * k / n;
    l.push_back({ c.x + r * std::cos(a), c.y + r * std::sin(a) });
  }
  return l;
}

bool Throws(std::vector<Loop> loops, const std::string& word)
{
  try
  {
    Domain d(std::move(loops));
  }
  catch (const InputError& e)
  {
    return std::string(e.what()).find(word) != std::string::npos;
  }
  return false;
}
}

int main()
{
  // An L-shape with a circular hole.
  const Loop outer{ { 0, 0 }, { 10, 0 }, { 10, 5 }, { 5, 5 }, { 5, 10 }, { 0, 10 } };
  const Loop hole = Circle({ 2.5, 2.5 }, 1.5, 64, false);
  Domain d({ outer, hole });
  const double holeArea = 0.5 * 64 * 1.5 * 1.5 * std::sin(2 * M_PI / 64);
  AQM_CHECK(std::fabs(d.GetArea() - (75.0 - holeArea)) < 1e-9, "even-odd area");
  AQM_CHECK(d.GetDepths()[0] == 0 && d.GetDepths()[1] == 1, "nesting depths");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 11.0);
  int wrong = 0;
  for (int k = 0; k < 20000; ++k)
  {
    const Vec2 p{ u(rng), u(rng) };
    const bool inOuter = p.x > 0 && p.x < 10 && p.y > 0 && p.y < 10 && !(p.x > 5 && p.y > 5);
    bool inHole = false;
    for (size_t i = 0, j = hole.size() - 1; i < hole.size(); j = i++)
    {
      if ((hole[i].y > p.y) != (hole[j].y > p.y) &&
        p.x < hole[j].x + (p.y - hole[j].y) * (hole[i].x - hole[j].x) / (hole[i].y - hole[j].y))
      {
        inHole = !inHole;
      }
    }
    wrong += d.Inside(p) != (inOuter && !inHole);
  }
  AQM_CHECK(
    wrong == 0, "inside test agrees with brute force on 20000 points (" << wrong << " wrong)");
  AQM_CHECK(std::fabs(d.Integrate([](Vec2) { return 1.0; }) - d.GetArea()) < 0.01 * d.GetArea(),
    "integral of 1 is the area");

  // Walls through the raster's cell centres: a channel [0, 6] x [0, 1] less a step [0, w] x [0, h]
  // (six segments: a raster of 20 x 4 cells of 0.3 x 0.25). With h = 0.375 the step's top lies on
  // the centre line of the second row, with w = 1.05 its face on that of the fourth column, and
  // (1.05, 0.375) is a centre itself. Every point off the walls by more than 1e-6 is classified
  // as it is (before the raster gave such centres another reference point, the lower half of the
  // row under the step's top came out inside: the backward-facing step's packing put nodes
  // there).
  for (const double w : { 1.0, 1.05 })
  {
    for (const double h : { 0.375, 0.5 })
    {
      const Domain step({ { { w, 0 }, { 6, 0 }, { 6, 1 }, { 0, 1 }, { 0, h }, { w, h } } });
      std::uniform_real_distribution<double> ux(0.0, 6.0), uy(0.0, 1.0);
      int misclassified = 0;
      for (int k = 0; k < 20000; ++k)
      {
        const Vec2 p{ ux(rng), uy(rng) };
        if (std::fabs(p.x - w) < 1e-6 || std::fabs(p.y - h) < 1e-6)
        {
          continue;
        }
        misclassified += step.Inside(p) != !(p.x < w && p.y < h);
      }
      AQM_CHECK(misclassified == 0,
        "a step " << w << " x " << h << ": " << misclassified << " of 20000 points misclassified");
    }
  }
  AQM_CHECK(d.Crosses({ 7, 2 }, { 7, 7 }), "segment leaving through the re-entrant part crosses");
  AQM_CHECK(!d.Crosses({ 6, 1 }, { 9, 4 }), "segment inside does not cross");
  // Leaving a boundary point (a boundary node's insertions and moves start there): inwards is no
  // crossing, on an axis-aligned side, from a vertex, and from points interpolated on slanted
  // segments (whose rounding puts them on either side); going on through the boundary is.
  AQM_CHECK(!d.Crosses({ 7, 0 }, { 7, 2 }), "inwards from a point on a side");
  AQM_CHECK(d.Crosses({ 7, 0 }, { 7, 7 }), "from a side out through the re-entrant part");
  AQM_CHECK(!d.Crosses({ 10, 0 }, { 9, 1 }), "inwards from a corner");
  int wrongFromHole = 0, missedThroughHole = 0;
  for (size_t i = 0; i < hole.size(); ++i)
  {
    const Vec2 a = hole[i], b = hole[(i + 1) % hole.size()];
    for (double t : { 0.1, 0.3, 0.7, 0.9 })
    {
      const Vec2 p = (1.0 - t) * a + t * b;
      const Vec2 out = (1.0 / Norm(p - Vec2{ 2.5, 2.5 })) * (p - Vec2{ 2.5, 2.5 });
      wrongFromHole += d.Crosses(p, p + 0.5 * out);
      missedThroughHole += !d.Crosses(p, p - 4.0 * out);
    }
  }
  AQM_CHECK(wrongFromHole == 0,
    "leaving a hole's slanted segments outwards is no crossing (" << wrongFromHole << " of 256)");
  AQM_CHECK(missedThroughHole == 0,
    "crossing a hole to its far side is (" << missedThroughHole << " of 256 missed)");
  // Nearest boundary point against a scan of every segment in loop order (the first nearest wins):
  // points on the boundary (the raster path), near it, and far from it (the whole-boundary path),
  // on a finely drawn hole (2000 segments) so that the raster matters.
  {
    const Domain fine({ outer, Circle({ 2.5, 2.5 }, 1.5, 2000, false) });
    const auto& loops = fine.GetLoops();
    auto scan = [&](Vec2 p)
    {
      Domain::BoundaryPoint b;
      for (size_t l = 0; l < loops.size(); ++l)
      {
        for (size_t k = 0; k < loops[l].size(); ++k)
        {
          const Vec2 a = loops[l][k], c = loops[l][(k + 1) % loops[l].size()];
          const double dist = DistanceToSegment(p, a, c);
          if (dist < b.Distance)
          {
            b.Loop = static_cast<int>(l);
            b.Index = static_cast<int>(k);
            b.Distance = dist;
          }
        }
      }
      return b;
    };
    int mismatches = 0, onBoundary = 0;
    std::uniform_real_distribution<double> t01(0.0, 1.0);
    for (int k = 0; k < 6000; ++k)
    {
      Vec2 p{ u(rng), u(rng) };
      double near = 0.05;
      if (k % 3 == 0)
      {
        // On a segment of the hole or of the outer loop.
        const Loop& l = loops[k % 2];
        const size_t i = static_cast<size_t>(t01(rng) * l.size()) % l.size();
        const double t = t01(rng);
        p = (1.0 - t) * l[i] + t * l[(i + 1) % l.size()];
        near = 1e-9;
      }
      const Domain::BoundaryPoint a = fine.Nearest(p, near), b = scan(p);
      mismatches += a.Loop != b.Loop || a.Index != b.Index || a.Distance != b.Distance;
      // Within the radius only: the same point when one is that close, none otherwise.
      const Domain::BoundaryPoint c = fine.Nearest(p, near, false);
      mismatches += b.Distance <= near
        ? c.Loop != b.Loop || c.Index != b.Index || c.Distance != b.Distance
        : c.Loop != -1;
      onBoundary += k % 3 == 0 && a.Distance <= 1e-9;
    }
    AQM_CHECK(mismatches == 0,
      "nearest boundary point as a full scan finds it, and within a radius ("
        << mismatches << " of 12000 differ)");
    AQM_CHECK(onBoundary == 2000, "points on the boundary are found on it (" << onBoundary << ")");
    // A radius far beyond the domain (the raster's cell indices once overflowed) and a point
    // outside the domain's box.
    for (const Vec2 p : { Vec2{ 2.5, 1.0 }, Vec2{ -50.0, 3.0 } })
    {
      const Domain::BoundaryPoint a = fine.Nearest(p, 1e9), b = scan(p);
      AQM_CHECK(a.Loop == b.Loop && a.Index == b.Index && a.Distance == b.Distance,
        "nearest with a huge radius (" << a.Distance << " against " << b.Distance << ")");
    }
    // At a vertex two segments are equally near: the earlier one in loop order.
    const Domain::BoundaryPoint v = fine.Nearest(outer[2], 1e-9);
    AQM_CHECK(v.Loop == 0 && v.Index == 1 && v.T == 1.0 && v.Distance == 0.0,
      "a vertex's nearest point is on the earlier segment (" << v.Index << ")");
  }
  AQM_CHECK(d.Corners(0, 30.0).size() == 6, "the L-shape has 6 corners");
  AQM_CHECK(d.Corners(1, 30.0).empty(), "a fine circle has no corner");
  // Regular 12-gons, turning by 30 degrees at every vertex, rotated, moved and scaled so that the
  // turns differ from 30 in their last bits: no corner at 30 on any of them, all twelve at 29.99.
  int atThreshold = 0, below = 0;
  for (int k = 0; k < 50; ++k)
  {
    Loop gon;
    for (int i = 0; i < 12; ++i)
    {
      const double t = 0.1 * k + M_PI * i / 6.0;
      gon.push_back({ 1e3 * k + (1.0 + k) * std::cos(t), -7.0 * k + (1.0 + k) * std::sin(t) });
    }
    const Domain g({ gon });
    atThreshold += static_cast<int>(g.Corners(0, 30.0).size());
    below += static_cast<int>(g.Corners(0, 29.99).size());
  }
  AQM_CHECK(atThreshold == 0 && below == 12 * 50,
    "regular 12-gons: " << atThreshold << " corners at 30 degrees, " << below << " at 29.99");

  AQM_CHECK(Throws({ { { 0, 0 }, { 2, 2 }, { 2, 0 }, { 0, 1 } } }, "intersects itself"), "bow-tie");
  AQM_CHECK(Throws({ outer, Circle({ 5, 5 }, 2, 16, true) }, "cross"), "crossing loops");
  AQM_CHECK(Throws({ { { 0, 0 }, { 1, 0 }, { 2, 0 } } }, "zero area"), "collinear loop");
  AQM_CHECK(Throws({ { { 0, 0 }, { 1, 0 } } }, "fewer than 3"), "two-point loop");
  AQM_CHECK(Throws({ { { 0, 0 }, { NAN, 0 }, { 1, 1 } } }, "NaN"), "NaN coordinate");
  AQM_CHECK(Throws({ { { 0, 0 }, { 2, 0 }, { 1, 0 }, { 1, 1 } } }, "loop 0"), "fold-back");
  return aqmtest::Finish("TestDomain");
}
