// The recut of leftover triangles (aqm::RecutLeftoverTriangles) on small quad-dominant meshes: a
// triangle, one or two quads and a triangle inside a grid become the grid's cells; a recut that
// would remove fewer irregular vertices than asked, make a quad not strictly convex or leave a
// node out of the mesh is not made; the area covered, the boundary and the manifold stay.
#include "Core/aqmPredicates.h"
#include "Core/aqmQuadConversion.h"
#include "aqmMeshTest.h"
#include "aqmTest.h"

#include <cmath>
#include <map>
#include <set>

using namespace aqm;
using aqmtest::Area;
using aqmtest::Edges;
using aqmtest::StrictlyConvex;

namespace
{
const auto Isotropic = [](Vec2) { return Metric{ 1.0, 0.0, 1.0 }; };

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

std::set<std::pair<int, int>> BoundaryEdges(const MixedMesh& m)
{
  std::set<std::pair<int, int>> boundary;
  for (const auto& [e, n] : Edges(m))
  {
    if (n == 1)
    {
      boundary.insert(e);
    }
  }
  return boundary;
}

/// Checks what every recut must keep, and returns the recuts made.
int RecutAndCheck(MixedMesh& m, int maxQuads, const char* what, int minimumGain = MinimumRecutGain)
{
  const double area = Area(m);
  const size_t nodes = NodesUsed(m);
  const auto boundary = BoundaryEdges(m);
  const int recuts = RecutLeftoverTriangles(m, Isotropic, maxQuads, 5, minimumGain);
  AQM_CHECK(std::fabs(Area(m) - area) < 1e-12 * std::max(1.0, area),
    what << ": the area covered stays " << area << ", got " << Area(m));
  AQM_CHECK(NodesUsed(m) == nodes, what << ": every node stays in the mesh");
  AQM_CHECK(StrictlyConvex(m), what << ": every quad strictly convex and counter-clockwise");
  int overused = 0;
  for (const auto& [e, n] : Edges(m))
  {
    overused += n > 2;
  }
  AQM_CHECK(overused == 0 && BoundaryEdges(m) == boundary,
    what << ": each edge a side of one or two elements (" << overused
         << " of more), the boundary the same");
  return recuts;
}

/// A grid of nx x ny unit cells whose middle row's cells 1 to n hold a leftover triangle, n - 1
/// parallelograms and another leftover triangle (each cell's diagonal from its lower right to its
/// upper left node, the triangles at both ends).
MixedMesh GridWithStrip(int nx, int ny, int n)
{
  MixedMesh m;
  for (int y = 0; y <= ny; ++y)
  {
    for (int x = 0; x <= nx; ++x)
    {
      m.Points.push_back({ static_cast<double>(x), static_cast<double>(y) });
    }
  }
  auto id = [nx](int x, int y) { return (nx + 1) * y + x; };
  const int row = ny / 2;
  for (int y = 0; y < ny; ++y)
  {
    for (int x = 0; x < nx; ++x)
    {
      if (y != row || x < 1 || x > n)
      {
        m.Quads.push_back({ { id(x, y), id(x + 1, y), id(x + 1, y + 1), id(x, y + 1) } });
      }
    }
  }
  m.Triangles.push_back({ { id(1, row), id(2, row), id(1, row + 1) } });
  for (int x = 2; x <= n; ++x)
  {
    m.Quads.push_back({ { id(x, row), id(x + 1, row), id(x, row + 1), id(x - 1, row + 1) } });
  }
  m.Triangles.push_back({ { id(n + 1, row), id(n + 1, row + 1), id(n, row + 1) } });
  return m;
}

/// The interior nodes of an nx x ny grid whose degree is not 4.
int IrregularGridNodes(const MixedMesh& m, int nx, int ny)
{
  std::map<int, int> degree;
  for (const auto& [e, n] : Edges(m))
  {
    ++degree[e.first];
    ++degree[e.second];
  }
  int irregular = 0;
  for (int y = 1; y < ny; ++y)
  {
    for (int x = 1; x < nx; ++x)
    {
      irregular += degree[(nx + 1) * y + x] != 4;
    }
  }
  return irregular;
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
    // Asked for two, the recut makes the two squares along the cut 1-4 (the other two cuts would
    // make corners of 180 degrees).
    AQM_CHECK(
      RecutAndCheck(m, 1, "strip, two asked", 2) == 1 && m.Triangles.empty() && m.Quads.size() == 2,
      "strip, two asked: two quads, no triangle");
    for (const auto& q : m.Quads)
    {
      const std::set<int> v(q.begin(), q.end());
      AQM_CHECK(v.count(1) && v.count(4), "strip, two asked: both quads along the cut 1-4");
    }
    MixedMesh n;
    n.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    n.Triangles = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };
    AQM_CHECK(RecutAndCheck(n, 0, "square") == 0 && n.Triangles.size() == 2, "square: left alone");
  }
  // Two triangles whose union is a dart (a reflex corner at node 2): no recut, even when one
  // irregular vertex removed would do (the triangles' centres are two).
  {
    MixedMesh m;
    m.Points = { { 0, 0 }, { 2, 0 }, { 1, 0.5 }, { 1, 2 } };
    m.Triangles = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };
    AQM_CHECK(RecutAndCheck(m, 1, "dart", 1) == 0 && m.Triangles.size() == 2, "dart: left alone");
  }
  // A node whose every element is in the region (triangle, quad, triangle around it): recut into
  // the region's boundary alone (a strictly convex quad), it would be left out. No recut, even
  // when one irregular vertex removed would do.
  {
    MixedMesh m;
    m.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { -1, 1 }, { -1, -1 } };
    // Around node 0: triangle (0, 4, 1), quad (0, 1, 2, 3), triangle (0, 3, 4).
    m.Triangles = { { { 0, 4, 1 } }, { { 0, 3, 4 } } };
    m.Quads = { { { 0, 1, 2, 3 } } };
    AQM_CHECK(RecutAndCheck(m, 1, "fan", 1) == 0 && m.Triangles.size() == 2, "fan: left alone");
  }
  // The strip inside a 4 x 3 grid of unit cells: the diagonals it shares with its triangles give
  // two interior nodes degree 5. The cut between the strip's middle nodes removes the triangles'
  // centres and brings both nodes to degree 4: four irregular vertices. Two quads between the
  // triangles (a 5 x 3 grid): the same with the grid's three cells.
  for (const int n : { 2, 3 })
  {
    const int nx = n + 2, ny = 3;
    MixedMesh m = GridWithStrip(nx, ny, n);
    AQM_CHECK(IrregularGridNodes(m, nx, ny) == 2, n << " cells: two nodes of degree 5 before");
    MixedMesh apart = m;
    AQM_CHECK(RecutAndCheck(apart, n - 2, "grid, too few quads between") == 0 &&
        apart.Triangles.size() == 2,
      n << " cells: with fewer quads allowed between them, the triangles are too far apart");
    AQM_CHECK(RecutAndCheck(m, n - 1, "grid") == 1 && m.Triangles.empty() &&
        static_cast<int>(m.Quads.size()) == nx * ny,
      n << " cells: the strip recut into the grid's cells");
    AQM_CHECK(IrregularGridNodes(m, nx, ny) == 0, n << " cells: every interior node of degree 4");
  }
  return aqmtest::Finish("TestLeftoverRecut");
}
