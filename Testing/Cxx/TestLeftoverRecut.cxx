// The recut of leftover triangles (aqm::RecutLeftoverTriangles) on small quad-dominant meshes: a
// triangle, a quad and a triangle inside a grid become the grid's two cells; a recut that would
// remove fewer than three irregular vertices, make a quad not strictly convex or leave a node
// out of the mesh is not made; the area covered stays the same.
#include "Core/aqmPredicates.h"
#include "Core/aqmQuadConversion.h"
#include "aqmTest.h"

#include <cmath>
#include <set>

using namespace aqm;

namespace
{
const auto Isotropic = [](Vec2) { return Metric{ 1.0, 0.0, 1.0 }; };

double Area(const MixedMesh& m)
{
  double a = 0.0;
  auto add = [&](const int* v, int n)
  {
    for (int j = 0; j < n; ++j)
    {
      const Vec2 p = m.Points[v[j]], q = m.Points[v[(j + 1) % n]];
      a += 0.5 * (p.x * q.y - p.y * q.x);
    }
  };
  for (const auto& q : m.Quads)
  {
    add(q.data(), 4);
  }
  for (const auto& t : m.Triangles)
  {
    add(t.data(), 3);
  }
  return a;
}

bool StrictlyConvex(const MixedMesh& m)
{
  for (const auto& q : m.Quads)
  {
    for (int j = 0; j < 4; ++j)
    {
      if (Orient2D(m.Points[q[(j + 3) % 4]], m.Points[q[j]], m.Points[q[(j + 1) % 4]]) <= 0)
      {
        return false;
      }
    }
  }
  return true;
}

size_t NodesUsed(const MixedMesh& m)
{
  std::set<int> used;
  for (const auto& q : m.Quads)
  {
    used.insert(q.begin(), q.end());
  }
  for (const auto& t : m.Triangles)
  {
    used.insert(t.begin(), t.end());
  }
  return used.size();
}

/// Checks what every recut must keep, and returns the recuts made.
int RecutAndCheck(MixedMesh& m, int maxQuads, const char* what)
{
  const double area = Area(m);
  const size_t nodes = NodesUsed(m);
  const int recuts = RecutLeftoverTriangles(m, Isotropic, maxQuads);
  AQM_CHECK(std::fabs(Area(m) - area) < 1e-12 * std::max(1.0, area),
    what << ": the area covered stays " << area << ", got " << Area(m));
  AQM_CHECK(NodesUsed(m) == nodes, what << ": every node stays in the mesh");
  AQM_CHECK(StrictlyConvex(m), what << ": every quad strictly convex and counter-clockwise");
  return recuts;
}
}

int main()
{
  // A 2 x 1 strip: triangle, parallelogram, triangle. The cut between the middle nodes would make
  // two squares, but every node is on the boundary: it removes the two triangles' centres only,
  // fewer than the three irregular vertices a recut must remove. No recut; nor of the two
  // triangles of a unit square.
  {
    MixedMesh m;
    m.Points = { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 0, 1 }, { 1, 1 }, { 2, 1 } };
    m.Triangles = { { { 0, 1, 3 } }, { { 2, 5, 4 } } };
    m.Quads = { { { 1, 2, 4, 3 } } };
    AQM_CHECK(RecutAndCheck(m, 1, "strip") == 0 && m.Triangles.size() == 2, "strip: left alone");
    MixedMesh n;
    n.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    n.Triangles = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };
    AQM_CHECK(RecutAndCheck(n, 0, "square") == 0 && n.Triangles.size() == 2, "square: left alone");
  }
  // Two triangles whose union is a dart (a reflex corner at node 2): no recut.
  {
    MixedMesh m;
    m.Points = { { 0, 0 }, { 2, 0 }, { 1, 0.5 }, { 1, 2 } };
    m.Triangles = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };
    AQM_CHECK(RecutAndCheck(m, 1, "dart") == 0 && m.Triangles.size() == 2, "dart: left alone");
  }
  // A node whose every element is in the region (triangle, quad, triangle around it): recut into
  // the region's boundary alone, it would be left out. No recut.
  {
    MixedMesh m;
    m.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { -1, 1 }, { -1, -1 } };
    // Around node 0: triangle (0, 4, 1), quad (0, 1, 2, 3), triangle (0, 3, 4).
    m.Triangles = { { { 0, 4, 1 } }, { { 0, 3, 4 } } };
    m.Quads = { { { 0, 1, 2, 3 } } };
    AQM_CHECK(RecutAndCheck(m, 1, "fan") == 0 && m.Triangles.size() == 2, "fan: left alone");
  }
  // The strip of the first case inside a 4 x 3 grid of unit cells: the diagonals it shares with
  // its triangles give two interior nodes degree 5. The cut between the strip's middle nodes
  // removes the triangles' centres and brings both nodes to degree 4: four irregular vertices.
  {
    MixedMesh m;
    for (int y = 0; y <= 3; ++y)
    {
      for (int x = 0; x <= 4; ++x)
      {
        m.Points.push_back({ static_cast<double>(x), static_cast<double>(y) });
      }
    }
    auto id = [](int x, int y) { return 5 * y + x; };
    for (int y = 0; y < 3; ++y)
    {
      for (int x = 0; x < 4; ++x)
      {
        if (y == 1 && (x == 1 || x == 2))
        {
          continue;
        }
        m.Quads.push_back({ { id(x, y), id(x + 1, y), id(x + 1, y + 1), id(x, y + 1) } });
      }
    }
    // The middle row's cells 1 and 2: triangle, parallelogram, triangle.
    m.Triangles = { { { id(1, 1), id(2, 1), id(1, 2) } }, { { id(3, 1), id(3, 2), id(2, 2) } } };
    m.Quads.push_back({ { id(2, 1), id(3, 1), id(2, 2), id(1, 2) } });
    MixedMesh apart = m;
    AQM_CHECK(RecutAndCheck(apart, 0, "grid, no quad between") == 0 && apart.Triangles.size() == 2,
      "grid: with no quad allowed between them, the triangles are too far apart");
    AQM_CHECK(RecutAndCheck(m, 1, "grid") == 1 && m.Triangles.empty() && m.Quads.size() == 12,
      "grid: the strip recut into the grid's two cells");
    // Every interior node of the grid has degree 4 again.
    std::set<std::pair<int, int>> edges;
    for (const auto& q : m.Quads)
    {
      for (int j = 0; j < 4; ++j)
      {
        edges.insert({ std::min(q[j], q[(j + 1) % 4]), std::max(q[j], q[(j + 1) % 4]) });
      }
    }
    for (int y = 1; y < 3; ++y)
    {
      for (int x = 1; x < 4; ++x)
      {
        int degree = 0;
        for (const auto& e : edges)
        {
          degree += e.first == id(x, y) || e.second == id(x, y);
        }
        AQM_CHECK(degree == 4, "grid: node (" << x << ", " << y << ") of degree " << degree);
      }
    }
  }
  return aqmtest::Finish("TestLeftoverRecut");
}
