// The spatial searches on graded data: the packing's point grid (aqmPointGrid.h), whose crowded
// bins are split as quadtrees, and the background mesh's triangle bins (aqmMetricField.h), split
// the same way.
// - PointGrid: every point in a query box is visited, once; on points whose density varies by
//   1e6, a query visits few more points than its box holds (a uniform grid visited thousands).
// - MeshMetricField: the field with its bins split is the one without, bit for bit, inside the
//   mesh (on vertices and edges too, where the triangle chosen decides the last bits) and outside.
// - Domain::Nearest (rings of raster cells, crowded cells as quadtrees): the same boundary point
//   as a scan of every segment, bit for bit, on a finely drawn small loop in a coarse large one.
#include "Core/aqmDomain.h"
#include "Core/aqmMetric.h"
#include "Core/aqmMetricField.h"
#include "Core/aqmPointGrid.h"
#include "aqmTest.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

using namespace aqm;

namespace
{
/// Points in the unit square: a uniform half and a half crowded into [0, 1e-3]^2, a stack of 40
/// copies of one point (more than a leaf holds, split down to the depth limit) and a few outside
/// the grid's box (clamped into its border bins).
std::vector<Vec2> GradedPoints(aqmtest::Random& random)
{
  std::vector<Vec2> p;
  for (int k = 0; k < 10000; ++k)
  {
    p.push_back({ random.Uniform(0, 1), random.Uniform(0, 1) });
    p.push_back({ random.Uniform(0, 1e-3), random.Uniform(0, 1e-3) });
  }
  for (int k = 0; k < 40; ++k)
  {
    p.push_back({ 2.5e-4, 2.5e-4 });
  }
  for (int k = 0; k < 20; ++k)
  {
    p.push_back({ random.Uniform(-0.1, 1.1), random.Uniform(1.0, 1.2) });
    p.push_back({ random.Uniform(-0.2, 0.0), random.Uniform(-0.1, 1.1) });
  }
  return p;
}

void CheckPointGrid()
{
  aqmtest::Random random(11);
  const std::vector<Vec2> points = GradedPoints(random);
  const int n = static_cast<int>(points.size());
  PointGrid grid;
  // The packing's bin size: sqrt(2 area / count).
  grid.Reset({ 0, 0 }, { 1, 1 }, std::sqrt(2.0 / n));
  // Queries between insertions too: the grid grows while the packing inserts.
  long visitedFine = 0, inBoxFine = 0, queriesFine = 0;
  std::vector<int> seen(n, -1);
  int query = 0;
  for (int inserted = 0; inserted < n;)
  {
    const int upTo = std::min(n, inserted + 4000);
    for (; inserted < upTo; ++inserted)
    {
      grid.Insert(inserted, points[inserted]);
    }
    for (int k = 0; k < 400; ++k, ++query)
    {
      const bool fine = k % 2 == 0;
      const Vec2 c = fine ? Vec2{ random.Uniform(0, 1e-3), random.Uniform(0, 1e-3) }
                          : Vec2{ random.Uniform(-0.2, 1.2), random.Uniform(-0.2, 1.2) };
      const double e = fine ? std::exp(random.Uniform(std::log(1e-6), std::log(1e-4)))
                            : std::exp(random.Uniform(std::log(1e-3), std::log(0.3)));
      const Vec2 ext{ e, e * random.Uniform(0.2, 1.0) };
      int visited = 0, twice = 0;
      grid.ForEachInBox(c, ext,
        [&](int id)
        {
          twice += seen[id] == query;
          seen[id] = query;
          ++visited;
        });
      int missed = 0, inBox = 0;
      for (int id = 0; id < inserted; ++id)
      {
        if (std::fabs(points[id].x - c.x) <= ext.x && std::fabs(points[id].y - c.y) <= ext.y)
        {
          ++inBox;
          missed += seen[id] != query;
        }
      }
      AQM_CHECK(missed == 0 && twice == 0,
        "query " << query << " at (" << c.x << ", " << c.y << ") +- (" << ext.x << ", " << ext.y
                 << "): " << missed << " of the " << inBox << " points in the box missed, " << twice
                 << " visited twice");
      if (fine && inserted == n)
      {
        visitedFine += visited;
        inBoxFine += inBox;
        ++queriesFine;
      }
    }
  }
  // With uniform bins alone, a query in the crowded corner visits its whole bin (10,000 points).
  const double perQuery = static_cast<double>(visitedFine) / queriesFine;
  const double perBox = static_cast<double>(inBoxFine) / queriesFine;
  std::cout << "point grid: " << perQuery << " points visited per query in the crowded corner, "
            << perBox << " in the box\n";
  AQM_CHECK(perQuery <= 4.0 * perBox + 64.0,
    "crowded corner: " << perQuery << " points visited per query for " << perBox << " in the box");
}

/// A background mesh of the unit square graded towards the origin (node i at (i/n)^3: spacings
/// from 1/n^3 to 3/n), two triangles per cell, a random metric at each point.
void CheckMeshMetricField()
{
  aqmtest::Random random(5);
  const int n = 60;
  std::vector<Vec2> points;
  std::vector<Metric> metrics;
  auto at = [&](int i) { return std::pow(static_cast<double>(i) / n, 3.0); };
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      points.push_back({ at(i), at(j) });
      const double a = random.Uniform(0, M_PI), h = std::exp(random.Uniform(-8, 0));
      metrics.push_back(
        FromDirectionSizeAspect({ std::cos(a), std::sin(a) }, h, random.Uniform(1, 20)));
    }
  }
  std::vector<std::array<int, 3>> triangles;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      // Alternating diagonals, and one triangle flat (area 0: skipped by the field).
      triangles.push_back({ a, b, (i + j) % 2 ? c : d });
      triangles.push_back(
        (i + j) % 2 ? std::array<int, 3>{ a, c, d } : std::array<int, 3>{ b, c, d });
    }
  }
  triangles.push_back({ 0, 1, 2 });
  const MeshMetricField split(points, triangles, metrics, 2);
  const MeshMetricField plain(points, triangles, metrics, 1 << 30);
  int differ = 0, probes = 0;
  auto probe = [&](Vec2 p)
  {
    const Metric a = split.At(p), b = plain.At(p);
    ++probes;
    if (std::memcmp(&a, &b, sizeof(Metric)) != 0)
    {
      if (++differ <= 5)
      {
        std::cerr << "differ at (" << p.x << ", " << p.y << "): " << a.xx << " " << a.xy << " "
                  << a.yy << " against " << b.xx << " " << b.xy << " " << b.yy << "\n";
      }
    }
  };
  for (const Vec2& v : points)
  {
    probe(v);
  }
  for (const auto& t : triangles)
  {
    const Vec2 a = points[t[0]], b = points[t[1]], c = points[t[2]];
    probe(0.5 * (a + b));
    probe((1.0 / 3.0) * (a + b + c));
  }
  for (int k = 0; k < 20000; ++k)
  {
    const double s = std::exp(random.Uniform(std::log(1e-7), 0.0));
    probe({ s * random.Uniform(0, 1), s * random.Uniform(0, 1) });
    probe({ random.Uniform(-0.3, 1.3), random.Uniform(-0.3, 1.3) }); // outside too
  }
  AQM_CHECK(differ == 0, differ << " of " << probes << " probes differ with the bins split");
  // Inside the mesh the leaf answers: near the origin a bin holds 392 triangles.
  const MeshMetricField byDefault(points, triangles, metrics);
  double scannedSplit = 0.0, scannedPlain = 0.0;
  for (int k = 0; k < 1000; ++k)
  {
    const Vec2 p{ random.Uniform(0, 0.01), random.Uniform(0, 0.01) };
    scannedSplit += byDefault.Scanned(p) / 1000.0;
    scannedPlain += plain.Scanned(p) / 1000.0;
  }
  std::cout << "background mesh: " << scannedSplit << " triangles scanned per lookup near the "
            << "origin, " << scannedPlain << " with its bins unsplit\n";
  AQM_CHECK(scannedSplit <= 48.0 && scannedPlain >= 200.0,
    "triangles scanned per lookup: " << scannedSplit << " split, " << scannedPlain << " unsplit");
}

/// The nearest boundary point by a scan of every segment in order, as Domain::Nearest documents.
Domain::BoundaryPoint ScanNearest(const Domain& d, Vec2 p, double near, bool wholeBoundary)
{
  Domain::BoundaryPoint best;
  for (size_t l = 0; l < d.GetLoops().size(); ++l)
  {
    const Loop& loop = d.GetLoops()[l];
    for (size_t i = 0; i < loop.size(); ++i)
    {
      const Vec2 a = loop[i], e = loop[(i + 1) % loop.size()] - a;
      const double l2 = Dot(e, e);
      const double t = l2 > 0.0 ? std::min(1.0, std::max(0.0, Dot(p - a, e) / l2)) : 0.0;
      const double distance = Norm(p - (a + t * e));
      if (distance < best.Distance)
      {
        best = { static_cast<int>(l), static_cast<int>(i), t, distance };
      }
    }
  }
  // A margin not below 1e300 (or not finite) is none: the whole boundary or nothing.
  const bool within = near < 1e300 && best.Distance <= near;
  return within || wholeBoundary ? best : Domain::BoundaryPoint();
}

void CheckNearest()
{
  // A coarse circle of radius 10 around a finely drawn wavy loop of radius 0.1 (3000 points: the
  // raster's cells there hold hundreds of segments) and a square hole.
  std::vector<Loop> loops(3);
  for (int k = 0; k < 64; ++k)
  {
    loops[0].push_back({ 10 * std::cos(2 * M_PI * k / 64), 10 * std::sin(2 * M_PI * k / 64) });
  }
  for (int k = 0; k < 3000; ++k)
  {
    const double a = -2 * M_PI * k / 3000, r = 0.1 * (1 + 0.2 * std::sin(40 * a));
    loops[1].push_back({ 2 + r * std::cos(a), r * std::sin(a) });
  }
  loops[2] = { { -5, -5 }, { -5, -4 }, { -4, -4 }, { -4, -5 } };
  const Domain d(loops);
  aqmtest::Random random(3);
  int differ = 0, probes = 0, found = 0;
  auto probe = [&](Vec2 p, double near, bool whole)
  {
    const Domain::BoundaryPoint a = d.Nearest(p, near, whole), b = ScanNearest(d, p, near, whole);
    ++probes;
    found += a.Loop >= 0;
    if (a.Loop != b.Loop || a.Index != b.Index || std::memcmp(&a.T, &b.T, sizeof(double)) != 0 ||
      std::memcmp(&a.Distance, &b.Distance, sizeof(double)) != 0)
    {
      if (++differ <= 5)
      {
        std::cerr << "nearest to (" << p.x << ", " << p.y << ") within " << near << ": loop "
                  << a.Loop << " segment " << a.Index << " at " << a.Distance << ", the scan "
                  << b.Loop << " " << b.Index << " at " << b.Distance << "\n";
      }
    }
  };
  for (int k = 0; k < 20000; ++k)
  {
    const double near = std::exp(random.Uniform(std::log(1e-6), std::log(30.0)));
    const bool whole = k % 3 == 0;
    const double r = std::exp(random.Uniform(std::log(1e-4), std::log(0.5)));
    const double a = random.Uniform(0, 2 * M_PI);
    probe({ 2 + r * std::cos(a), r * std::sin(a) }, near, whole);             // the fine loop
    probe({ random.Uniform(-12, 12), random.Uniform(-12, 12) }, near, whole); // anywhere
    const Loop& l = loops[k % 3];
    probe(l[static_cast<size_t>(k) % l.size()], near, whole); // vertices
  }
  // Edge cases: no margin, non-finite points, points far outside the raster.
  const double inf = std::numeric_limits<double>::infinity();
  for (const Vec2 p : { Vec2{ 2.1, 0.0 }, Vec2{ inf, 0.0 }, Vec2{ 0.0, -inf }, Vec2{ 1e6, -3e6 },
         Vec2{ -1e-300, 1e-300 }, loops[1][17], 0.5 * (loops[1][17] + loops[1][18]) })
  {
    for (const double near : { 0.0, 1e-9, 1.0, 1e299, inf })
    {
      probe(p, near, true);
      probe(p, near, false);
    }
  }
  // Near the fine loop, the quadtree measures few of its 3000 segments.
  double considered = 0.0;
  for (int k = 0; k < 1000; ++k)
  {
    const double a = random.Uniform(0, 2 * M_PI), r = random.Uniform(0.08, 0.13);
    int n = 0;
    d.Nearest({ 2 + r * std::cos(a), r * std::sin(a) }, 1e-3, false, &n);
    considered += n / 1000.0;
  }
  std::cout << "nearest: " << found << " of " << probes << " probes found a boundary point; "
            << considered << " segments measured per query near the fine loop\n";
  AQM_CHECK(considered <= 150.0, considered << " segments measured per query near the fine loop");
  AQM_CHECK(differ == 0, differ << " of " << probes << " nearest points differ from the scan's");
}
}

int main()
{
  CheckPointGrid();
  CheckMeshMetricField();
  CheckNearest();
  return aqmtest::Finish("TestSpatialSearch");
}
