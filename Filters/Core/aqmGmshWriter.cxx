#include "aqmGmshWriter.h"

#include "aqmEdgeKey.h"
#include "aqmError.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <type_traits>

namespace aqm
{
namespace
{
int CellSize(const std::array<int, 4>& cell)
{
  return cell[3] < 0 ? 3 : 4;
}

std::string PointName(int p, double x, double y)
{
  return "point " + std::to_string(p) + " (" + std::to_string(x) + ", " + std::to_string(y) + ")";
}

std::string PointName(const PlanarCellMesh& mesh, int p)
{
  return PointName(p, mesh.Points[p][0], mesh.Points[p][1]);
}

/// Twice the signed area, in the xy plane, of the polygon through `ids` (relative to the first
/// point, for precision far from the origin); xy(i) gives point i's coordinates.
template <typename XY, typename Ids>
double TwiceSignedArea(const XY& xy, const Ids& ids, size_t n)
{
  const auto o = xy(ids[0]);
  double a = 0.0;
  for (size_t i = 1; i + 1 < n; ++i)
  {
    const auto p = xy(ids[i]);
    const auto q = xy(ids[i + 1]);
    a += (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0]);
  }
  return a;
}

/// The points of `mesh` in the xy plane, for TwiceSignedArea and ChainBoundaryLoops.
auto MeshXY(const PlanarCellMesh& mesh)
{
  return [&mesh](int i) { return std::array<double, 2>{ mesh.Points[i][0], mesh.Points[i][1] }; };
}

/// Throws unless every cell has 3 or 4 distinct valid indices and a positive area.
void CheckCells(const PlanarCellMesh& mesh)
{
  if (mesh.Cells.empty())
  {
    throw InputError("the mesh has no cells");
  }
  const int np = static_cast<int>(mesh.Points.size());
  for (size_t c = 0; c < mesh.Cells.size(); ++c)
  {
    const auto& cell = mesh.Cells[c];
    const int n = CellSize(cell);
    for (int i = 0; i < n; ++i)
    {
      if (cell[i] < 0 || cell[i] >= np)
      {
        throw InputError("cell " + std::to_string(c) + " refers to point " +
          std::to_string(cell[i]) + ", which does not exist (" + std::to_string(np) + " points)");
      }
      for (int j = 0; j < i; ++j)
      {
        if (cell[i] == cell[j])
        {
          throw InputError(
            "cell " + std::to_string(c) + " uses point " + std::to_string(cell[i]) + " twice");
        }
      }
    }
    if (!(TwiceSignedArea(MeshXY(mesh), cell, n) > 0.0))
    {
      throw InputError("cell " + std::to_string(c) +
        " is clockwise or degenerate in the xy plane; Gmsh output needs counter-clockwise cells");
    }
  }
}

/// For every point, the next point along the boundary (-1 when not on it): the edges used by one
/// cell, in that cell's direction. Throws on edges shared by more than two cells or twice in the
/// same direction, and on points where the boundary touches itself.
/// A cell's edge, as the cell runs it.
struct EdgeUse
{
  std::uint64_t Key; ///< EdgeKey: smaller index in the high half, larger in the low half
  int Cell;
  int From, To;
  bool Forward() const { return From < To; } ///< the cell runs from the smaller index up
};

/// Every cell's edges, sorted by edge, then by cell: an edge's uses are consecutive.
std::vector<EdgeUse> EdgeUses(const PlanarCellMesh& mesh)
{
  std::vector<EdgeUse> uses;
  uses.reserve(mesh.Cells.size() * 4);
  for (size_t c = 0; c < mesh.Cells.size(); ++c)
  {
    const auto& cell = mesh.Cells[c];
    const int n = CellSize(cell);
    for (int i = 0; i < n; ++i)
    {
      const int a = cell[i], b = cell[(i + 1) % n];
      uses.push_back({ EdgeKey(a, b), static_cast<int>(c), a, b });
    }
  }
  std::sort(uses.begin(), uses.end(),
    [](const EdgeUse& u, const EdgeUse& v)
    { return u.Key != v.Key ? u.Key < v.Key : u.Cell < v.Cell; });
  return uses;
}

std::vector<int> BoundaryNext(const PlanarCellMesh& mesh)
{
  const std::vector<EdgeUse> uses = EdgeUses(mesh);
  std::vector<int> next(mesh.Points.size(), -1), previous(mesh.Points.size(), -1);
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i + 1;
    while (j < uses.size() && uses[j].Key == uses[i].Key)
    {
      ++j;
    }
    const int lo = static_cast<int>(uses[i].Key >> 32);
    const int hi = static_cast<int>(uses[i].Key & 0xffffffffu);
    const std::string edge =
      "the edge between points " + std::to_string(lo) + " and " + std::to_string(hi);
    if (j - i > 2)
    {
      throw InputError(
        edge + " is shared by " + std::to_string(j - i) + " cells (a non-manifold mesh)");
    }
    if (j - i == 2 && uses[i].Forward() == uses[i + 1].Forward())
    {
      throw InputError(edge + " runs the same way in cells " + std::to_string(uses[i].Cell) +
        " and " + std::to_string(uses[i + 1].Cell) + " (overlapping or inconsistently oriented)");
    }
    if (j - i == 1)
    {
      const int from = uses[i].From;
      const int to = uses[i].To;
      if (next[from] >= 0 || previous[to] >= 0)
      {
        throw InputError(PointName(mesh, next[from] >= 0 ? from : to) +
          " is on the boundary twice: the boundary touches itself there (non-manifold)");
      }
      next[from] = to;
      previous[to] = from;
    }
    i = j;
  }
  return next;
}

/// Appends the shortest decimal form of a number that reads back exactly (std::to_chars: locale
/// independent, whatever the stream's locale and flags), or a string as is.
template <typename T>
void Put(std::ostream& out, T v)
{
  if constexpr (std::is_arithmetic_v<T>)
  {
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof(buffer), v);
    out.write(buffer, r.ptr - buffer);
  }
  else
  {
    out << v;
  }
}

/// One line of the file: the values separated by spaces.
template <typename T, typename... Rest>
void Row(std::ostream& out, T first, Rest... rest)
{
  Put(out, first);
  ((out << ' ', Put(out, rest)), ...);
  out << '\n';
}

/// Bounding box (min x, y, z, max x, y, z) of the points `ids`.
std::array<double, 6> Bounds(const PlanarCellMesh& mesh, const std::vector<int>& ids)
{
  std::array<double, 6> b = { INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY };
  for (int p : ids)
  {
    for (int k = 0; k < 3; ++k)
    {
      b[k] = std::min(b[k], mesh.Points[p][k]);
      b[k + 3] = std::max(b[k + 3], mesh.Points[p][k]);
    }
  }
  return b;
}
}

std::vector<BoundaryLoop> ChainBoundaryLoops(
  const std::vector<int>& next, const std::function<std::array<double, 2>(int)>& xy)
{
  std::vector<char> visited(next.size(), 0);
  std::vector<BoundaryLoop> loops;
  for (size_t start = 0; start < next.size(); ++start)
  {
    if (next[start] < 0 || visited[start])
    {
      continue;
    }
    // The smallest unvisited boundary point starts its loop, so each loop starts at its smallest.
    BoundaryLoop loop;
    int p = static_cast<int>(start);
    do
    {
      if (next[p] < 0 || visited[p])
      {
        // A chain that ends, or runs into another loop (a successor shared: the boundary
        // touches itself there), instead of coming back to its start.
        const std::array<double, 2> x = xy(p);
        throw InputError(std::string(next[p] < 0 ? "the boundary is not closed at "
                                                 : "the boundary touches itself at ") +
          PointName(p, x[0], x[1]));
      }
      visited[p] = 1;
      loop.Nodes.push_back(p);
      p = next[p];
    } while (p != static_cast<int>(start));
    loop.SignedArea = 0.5 * TwiceSignedArea(xy, loop.Nodes, loop.Nodes.size());
    loops.push_back(std::move(loop));
  }
  if (loops.empty())
  {
    throw InputError("the mesh has no boundary (a closed surface cannot be written as planar)");
  }
  std::stable_sort(loops.begin(), loops.end(),
    [](const BoundaryLoop& a, const BoundaryLoop& b)
    {
      const double sa = std::abs(a.SignedArea), sb = std::abs(b.SignedArea);
      return sa != sb ? sa > sb : a.Nodes[0] < b.Nodes[0];
    });
  return loops;
}

std::vector<BoundaryLoop> FindBoundaryLoops(const PlanarCellMesh& mesh)
{
  CheckCells(mesh);
  return ChainBoundaryLoops(BoundaryNext(mesh), MeshXY(mesh));
}

namespace
{
/// A run of a loop's boundary edges on one curve (and, with regions, at cells of one region): the
/// edges from the loop's node First (after the loop is turned to start at a piece's first node)
/// to First + Edges (mod the loop's size).
struct CurvePiece
{
  int Loop = 0;     ///< 0-based, in file order
  size_t First = 0; ///< index in the turned loop's nodes
  size_t Edges = 0;
  int Curve = 0;    ///< the BoundaryCurve value (0: none given)
  int Region = 0;   ///< the index of its cells' region (0 without regions)
  int EndPoint = 0; ///< point entity at its last node (its own start for a closed piece)
  int StartPoint = 0;
};

/// The pieces of every loop (turned in place to start at a piece's first node), and their point
/// entities 1, 2, ... at the pieces' first nodes. Without curves and regions, a loop is one closed
/// piece from its smallest node, as before curves were written. With regions (`edgeRegion`, per
/// boundary point the region of the edge leaving it), a loop is also cut where that region
/// changes and at the nodes `interfaceEnd` marks (where an interface meets the boundary).
std::vector<CurvePiece> SplitLoops(const PlanarCellMesh& mesh, std::vector<BoundaryLoop>& loops,
  const std::vector<int>& edgeRegion, const std::vector<char>& interfaceEnd)
{
  std::vector<CurvePiece> pieces;
  const bool curves = !mesh.BoundaryCurve.empty();
  const bool regions = !edgeRegion.empty();
  if (curves && mesh.BoundaryCurve.size() != mesh.Points.size())
  {
    throw InputError("the BoundaryCurve array has " + std::to_string(mesh.BoundaryCurve.size()) +
      " values for " + std::to_string(mesh.Points.size()) + " points");
  }
  int point = 0;
  for (size_t k = 0; k < loops.size(); ++k)
  {
    std::vector<int>& nodes = loops[k].Nodes;
    const size_t n = nodes.size();
    auto curveAt = [&](size_t i) { return curves ? mesh.BoundaryCurve[nodes[i % n]] : 0; };
    auto regionAt = [&](size_t i) { return regions ? edgeRegion[nodes[i % n]] : 0; };
    std::vector<size_t> starts;
    for (size_t i = 0; i < n && (curves || regions); ++i)
    {
      if (curveAt(i) < 0)
      {
        throw InputError("the BoundaryCurve array is " + std::to_string(curveAt(i)) +
          ", not a curve number (>= 0), at the boundary " + PointName(mesh, nodes[i]));
      }
      if (curveAt(i) != curveAt(i + n - 1) || regionAt(i) != regionAt(i + n - 1) ||
        (regions && interfaceEnd[nodes[i]]))
      {
        starts.push_back(i);
      }
    }
    if (starts.empty())
    {
      starts.push_back(0);
    }
    std::rotate(nodes.begin(), nodes.begin() + static_cast<std::ptrdiff_t>(starts[0]), nodes.end());
    const size_t shift = starts[0];
    const int firstPoint = point + 1;
    for (size_t j = 0; j < starts.size(); ++j)
    {
      CurvePiece piece;
      piece.Loop = static_cast<int>(k);
      piece.First = starts[j] - shift;
      piece.Edges = (j + 1 < starts.size() ? starts[j + 1] - shift : n) - piece.First;
      piece.Curve = curveAt(piece.First);
      piece.Region = regionAt(piece.First);
      piece.StartPoint = ++point;
      piece.EndPoint = j + 1 < starts.size() ? point + 1 : firstPoint;
      pieces.push_back(piece);
    }
  }
  return pieces;
}

/// The regions of a mesh with PlanarCellMesh::Region: their labels, increasing (a region's index
/// is its place there), each cell's region, per boundary point the region of the boundary edge
/// leaving it (-1 elsewhere), and the interfaces' edges: those between cells of two regions,
/// directed as the cell of the lower region runs them (that region on the left). Empty without
/// regions. Call after the boundary check (FindBoundaryLoops): every edge is in one or two cells.
struct Regions
{
  struct Edge
  {
    int From, To, A, B; ///< A < B, the region indices on the left and on the right
  };
  std::vector<int> Labels;
  std::vector<int> OfCell;
  std::vector<int> EdgeRegion;
  std::vector<Edge> Interface;
};

Regions ReadRegions(const PlanarCellMesh& mesh)
{
  Regions r;
  if (mesh.Region.empty())
  {
    return r;
  }
  if (mesh.Region.size() != mesh.Cells.size())
  {
    throw InputError("the Region array has " + std::to_string(mesh.Region.size()) + " values for " +
      std::to_string(mesh.Cells.size()) + " cells");
  }
  r.Labels = mesh.Region;
  std::sort(r.Labels.begin(), r.Labels.end());
  r.Labels.erase(std::unique(r.Labels.begin(), r.Labels.end()), r.Labels.end());
  for (const int label : mesh.Region)
  {
    r.OfCell.push_back(static_cast<int>(
      std::lower_bound(r.Labels.begin(), r.Labels.end(), label) - r.Labels.begin()));
  }
  const std::vector<EdgeUse> uses = EdgeUses(mesh);
  r.EdgeRegion.assign(mesh.Points.size(), -1);
  for (size_t i = 0; i < uses.size();)
  {
    const size_t j = i + 1 < uses.size() && uses[i + 1].Key == uses[i].Key ? i + 2 : i + 1;
    if (j == i + 1)
    {
      r.EdgeRegion[uses[i].From] = r.OfCell[uses[i].Cell];
    }
    else
    {
      const EdgeUse& u = uses[i];
      const EdgeUse& v = uses[i + 1];
      const int a = r.OfCell[u.Cell], b = r.OfCell[v.Cell];
      if (a != b)
      {
        const EdgeUse& left = a < b ? u : v;
        r.Interface.push_back({ left.From, left.To, std::min(a, b), std::max(a, b) });
      }
    }
    i = j;
  }
  return r;
}

/// A run of interface edges between the same two regions (A on its left), from a vertex of the
/// interfaces to the next (a node on the boundary, or where other than two interface edges, or
/// two of different regions, meet), or closed (its first node repeated at the end, its smallest).
struct InterfacePiece
{
  int A = 0, B = 0;
  std::vector<int> Nodes;
  int StartPoint = 0, EndPoint = 0;
};

/// The interfaces' pieces: from each vertex in increasing order, along each edge leaving it (by
/// increasing end node), then the closed ones by their smallest node.
std::vector<InterfacePiece> ChainInterfaces(
  const Regions& regions, const std::vector<char>& onBoundary)
{
  const auto& edges = regions.Interface;
  const size_t np = onBoundary.size();
  std::vector<int> order(edges.size());
  for (size_t e = 0; e < edges.size(); ++e)
  {
    order[e] = static_cast<int>(e);
  }
  std::sort(order.begin(), order.end(),
    [&](int u, int v)
    {
      return edges[u].From != edges[v].From ? edges[u].From < edges[v].From
                                            : edges[u].To < edges[v].To;
    });
  std::vector<int> start(np + 1, 0), inCount(np, 0), inEdge(np, -1);
  for (const auto& e : edges)
  {
    ++start[e.From + 1];
  }
  for (size_t v = 0; v < np; ++v)
  {
    start[v + 1] += start[v];
  }
  for (size_t e = 0; e < edges.size(); ++e)
  {
    ++inCount[edges[e].To];
    inEdge[edges[e].To] = static_cast<int>(e);
  }
  auto vertex = [&](int v)
  {
    if (onBoundary[v] || inCount[v] != 1 || start[v + 1] - start[v] != 1)
    {
      return true;
    }
    const auto& in = edges[inEdge[v]];
    const auto& out = edges[order[start[v]]];
    return in.A != out.A || in.B != out.B;
  };
  std::vector<char> visited(edges.size(), 0);
  std::vector<InterfacePiece> pieces;
  auto walk = [&](int e)
  {
    InterfacePiece piece;
    piece.A = edges[e].A;
    piece.B = edges[e].B;
    piece.Nodes.push_back(edges[e].From);
    while (true)
    {
      visited[e] = 1;
      const int to = edges[e].To;
      piece.Nodes.push_back(to);
      if (to == piece.Nodes.front() || vertex(to))
      {
        break;
      }
      e = order[start[to]];
    }
    return piece;
  };
  for (size_t v = 0; v < np; ++v)
  {
    if (start[v + 1] == start[v] || !vertex(static_cast<int>(v)))
    {
      continue;
    }
    for (int i = start[v]; i < start[v + 1]; ++i)
    {
      pieces.push_back(walk(order[i]));
    }
  }
  for (const int e : order)
  {
    if (!visited[e])
    {
      InterfacePiece piece = walk(e); // closed: it comes back to its first node
      piece.Nodes.pop_back();
      std::rotate(piece.Nodes.begin(), std::min_element(piece.Nodes.begin(), piece.Nodes.end()),
        piece.Nodes.end());
      piece.Nodes.push_back(piece.Nodes.front());
      pieces.push_back(std::move(piece));
    }
  }
  return pieces;
}
}

namespace
{
/// The node at the middle of each edge of a second-order mesh's cells, by edge key (EdgeKey of
/// its two points), sorted (empty for a linear mesh). Throws where SecondOrder does not fit the
/// cells: not one set per cell, a triangle, 8-node and 9-node quads mixed, a point that does not
/// exist, two middle nodes for one edge, or a node that is the middle of two edges, a centre too,
/// or a corner.
std::vector<std::pair<std::uint64_t, int>> EdgeNodes(const PlanarCellMesh& mesh)
{
  std::vector<std::pair<std::uint64_t, int>> nodes;
  if (mesh.SecondOrder.empty())
  {
    return nodes;
  }
  if (mesh.SecondOrder.size() != mesh.Cells.size())
  {
    throw InputError("second-order nodes for " + std::to_string(mesh.SecondOrder.size()) +
      " cells of " + std::to_string(mesh.Cells.size()));
  }
  const int np = static_cast<int>(mesh.Points.size());
  const bool centres = mesh.SecondOrder[0][4] >= 0;
  // What each point is: free, a corner, a centre, or the middle of the edge of that key.
  constexpr std::uint64_t Free = ~std::uint64_t(0), Corner = Free - 1, Centre = Free - 2;
  std::vector<std::uint64_t> owner(mesh.Points.size(), Free);
  for (const auto& cell : mesh.Cells)
  {
    for (int k = 0; k < CellSize(cell); ++k)
    {
      owner[cell[k]] = Corner;
    }
  }
  auto claim = [&](size_t c, int p, std::uint64_t what)
  {
    if (p < 0 || p >= np)
    {
      throw InputError("cell " + std::to_string(c) + " refers to point " + std::to_string(p) +
        ", which does not exist (" + std::to_string(np) + " points)");
    }
    if (owner[p] != Free && (owner[p] != what || what == Centre))
    {
      throw InputError("cell " + std::to_string(c) + "'s second-order node " + PointName(mesh, p) +
        " is also " +
        (owner[p] == Corner ? std::string("a corner")
                            : (owner[p] == Centre ? "a centre" : "the middle of another edge")));
    }
    owner[p] = what;
  };
  nodes.reserve(4 * mesh.Cells.size());
  for (size_t c = 0; c < mesh.Cells.size(); ++c)
  {
    const auto& cell = mesh.Cells[c];
    const auto& extra = mesh.SecondOrder[c];
    if (CellSize(cell) != 4 || (extra[4] >= 0) != centres)
    {
      throw InputError("cell " + std::to_string(c) +
        (CellSize(cell) != 4 ? " is a triangle"
                             : " has a centre node where others have none, or "
                               "the other way round") +
        "; second-order Gmsh output takes quads of one kind only (8 or 9 nodes)");
    }
    for (int k = 0; k < 4; ++k)
    {
      const std::uint64_t key = EdgeKey(cell[k], cell[(k + 1) % 4]);
      claim(c, extra[k], key);
      nodes.emplace_back(key, extra[k]);
    }
    if (centres)
    {
      claim(c, extra[4], Centre);
    }
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  for (size_t i = 1; i < nodes.size(); ++i)
  {
    if (nodes[i].first == nodes[i - 1].first)
    {
      throw InputError("cells on the edge of points " + std::to_string(nodes[i].first >> 32) +
        " and " + std::to_string(nodes[i].first & 0xffffffffu) + " give it different middle nodes");
    }
  }
  return nodes;
}
}

/// A rigid motion of the mesh's plane, x -> R x + T (R the rotation of cosine C and sine S), z
/// shifted by T[2]: a $Periodic link's affine matrix.
struct Rigid
{
  double C = 1.0, S = 0.0;
  std::array<double, 3> T{ { 0.0, 0.0, 0.0 } };
  std::array<double, 3> operator()(const std::array<double, 3>& p) const
  {
    return { { C * p[0] - S * p[1] + T[0], S * p[0] + C * p[1] + T[1], p[2] + T[2] } };
  }
};

/// A $Periodic link: entity Tag of dimension Dim is its Master moved by Map, node for node.
struct PeriodicLink
{
  int Dim = 0, Tag = 0, Master = 0;
  Rigid Map;
  std::vector<std::pair<int, int>> Pairs; ///< (image point, source point)
};

/// The links of PlanarCellMesh::PeriodicSource: a loop piece (1 ... numPieces; `curveNodes(c)`
/// its ends, then its other nodes) whose other nodes all have their sources among another
/// piece's other nodes, one for one, by one rigid motion (a translation, or a rotation: the
/// translation of its first other node is tried first, then the motions that also take a second
/// node, or an end, to its source), its ends paired with that piece's ends by the same motion;
/// then a point entity (at node pointNodes[p]) whose node has a source on a point entity, by the
/// motion of a piece that pairs them, else the translation between them (links of points
/// first). Throws InputError on a PeriodicSource array of the wrong size, with an index out of
/// range, naming an image, or whose image points are in no link, and on a piece whose end has no
/// partner.
std::vector<PeriodicLink> PeriodicLinks(const PlanarCellMesh& mesh,
  const std::vector<int>& pointNodes, int numPieces,
  const std::function<std::vector<int>(int)>& curveNodes)
{
  std::vector<PeriodicLink> links;
  const std::vector<int>& source = mesh.PeriodicSource;
  if (source.empty())
  {
    return links;
  }
  const int np = static_cast<int>(mesh.Points.size());
  if (source.size() != mesh.Points.size())
  {
    throw InputError("the PeriodicSource array has " + std::to_string(source.size()) +
      " values for " + std::to_string(np) + " points");
  }
  for (int p = 0; p < np; ++p)
  {
    if (source[p] < -1 || source[p] >= np || source[p] == p)
    {
      throw InputError("the PeriodicSource array is " + std::to_string(source[p]) + " at " +
        PointName(mesh, p) + ": not -1 nor the index of another point");
    }
  }
  for (int p = 0; p < np; ++p)
  {
    if (source[p] >= 0 && source[source[p]] >= 0)
    {
      throw InputError("the PeriodicSource array at " + PointName(mesh, p) + " names " +
        PointName(mesh, source[p]) + ", itself an image: it must name its master");
    }
  }
  std::vector<int> all(mesh.Points.size());
  for (size_t p = 0; p < all.size(); ++p)
  {
    all[p] = static_cast<int>(p);
  }
  const auto box = Bounds(mesh, all);
  const double extent = std::hypot(box[3] - box[0], box[4] - box[1]);
  const double tol = 1e-7 * extent + 1e-300;
  // Rounding's traces (1e-14 for 0) as 0.
  auto clean = [](double v, double scale) { return std::fabs(v) <= 1e-12 * scale ? 0.0 : v; };
  // The translation from a source to its image.
  auto translation = [&](int image, int from)
  {
    const auto &a = mesh.Points[image], &b = mesh.Points[from];
    Rigid m;
    for (int k = 0; k < 3; ++k)
    {
      m.T[k] = clean(a[k] - b[k], extent);
    }
    return m;
  };
  // The rigid motion taking from0 to image0 and the direction from from0 to from1 to that from
  // image0 to image1 (the translation when from0 and from1 are too close).
  auto motion = [&](int image0, int from0, int image1, int from1)
  {
    const auto &a0 = mesh.Points[image0], &a1 = mesh.Points[image1];
    const auto &b0 = mesh.Points[from0], &b1 = mesh.Points[from1];
    const double ax = a1[0] - a0[0], ay = a1[1] - a0[1], bx = b1[0] - b0[0], by = b1[1] - b0[1];
    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    if (!(la > tol && lb > tol))
    {
      return translation(image0, from0);
    }
    Rigid m;
    m.C = clean((bx * ax + by * ay) / (la * lb), 1.0);
    m.S = clean((bx * ay - by * ax) / (la * lb), 1.0);
    m.T[0] = clean(a0[0] - (m.C * b0[0] - m.S * b0[1]), extent);
    m.T[1] = clean(a0[1] - (m.S * b0[0] + m.C * b0[1]), extent);
    m.T[2] = clean(a0[2] - b0[2], extent);
    return m;
  };
  auto maps = [&](const Rigid& m, int image, int from)
  {
    const auto x = m(mesh.Points[from]);
    const auto& y = mesh.Points[image];
    return std::hypot(x[0] - y[0], x[1] - y[1]) <= tol && std::fabs(x[2] - y[2]) <= tol;
  };
  // The piece of every node strictly inside one.
  std::vector<std::vector<int>> nodes(numPieces + 1);
  std::vector<int> pieceOf(np, 0);
  for (int c = 1; c <= numPieces; ++c)
  {
    nodes[c] = curveNodes(c);
    for (size_t i = 2; i < nodes[c].size(); ++i)
    {
      pieceOf[nodes[c][i]] = c;
    }
  }
  std::vector<PeriodicLink> curves;
  for (int c = 1; c <= numPieces; ++c)
  {
    const std::vector<int>& own = nodes[c];
    if (own.size() < 3 || source[own[2]] < 0 || pieceOf[source[own[2]]] == 0)
    {
      continue;
    }
    PeriodicLink link;
    link.Dim = 1;
    link.Tag = c;
    link.Master = pieceOf[source[own[2]]];
    const std::vector<int>& master = nodes[link.Master];
    if (link.Master == c || master.size() != own.size())
    {
      continue;
    }
    // The candidate motions, the translation first.
    std::vector<Rigid> candidates{ translation(own[2], source[own[2]]) };
    for (const size_t i : { own.size() - 1, size_t(0), size_t(1) })
    {
      if (i != 2 && source[own[i]] >= 0)
      {
        candidates.push_back(motion(own[2], source[own[2]], own[i], source[own[i]]));
      }
    }
    bool paired = false;
    for (const Rigid& m : candidates)
    {
      paired = true;
      for (size_t i = 2; paired && i < own.size(); ++i)
      {
        const int from = source[own[i]];
        paired = from >= 0 && pieceOf[from] == link.Master && maps(m, own[i], from);
      }
      for (size_t e = 0; paired && e < 2; ++e)
      {
        paired = maps(m, own[e], master[0]) || maps(m, own[e], master[1]);
      }
      if (paired)
      {
        link.Map = m;
        break;
      }
    }
    if (!paired)
    {
      continue;
    }
    for (size_t e = 0; e < 2; ++e)
    {
      link.Pairs.emplace_back(own[e], maps(link.Map, own[e], master[0]) ? master[0] : master[1]);
    }
    for (size_t i = 2; i < own.size(); ++i)
    {
      link.Pairs.emplace_back(own[i], source[own[i]]);
    }
    curves.push_back(link);
  }
  std::map<int, int> pointOf;
  for (size_t p = 0; p < pointNodes.size(); ++p)
  {
    pointOf[pointNodes[p]] = static_cast<int>(p) + 1;
  }
  for (size_t p = 0; p < pointNodes.size(); ++p)
  {
    const int node = pointNodes[p];
    const auto master = source[node] >= 0 ? pointOf.find(source[node]) : pointOf.end();
    if (master != pointOf.end())
    {
      PeriodicLink link;
      link.Tag = static_cast<int>(p) + 1;
      link.Master = master->second;
      link.Map = translation(node, source[node]);
      for (const PeriodicLink& curve : curves)
      {
        const std::pair<int, int> pair(node, source[node]);
        if (std::find(curve.Pairs.begin(), curve.Pairs.begin() + 2, pair) !=
          curve.Pairs.begin() + 2)
        {
          link.Map = curve.Map;
          break;
        }
      }
      link.Pairs.emplace_back(node, source[node]);
      links.push_back(link);
    }
  }
  links.insert(links.end(), curves.begin(), curves.end());
  // Every image point in a link: a piece whose points are images of no one other piece's (a
  // loop left whole without BoundaryCurve, pieces cut differently on both sides) is an error
  // rather than a file without its periodicity.
  std::vector<char> linked(np, 0);
  for (const PeriodicLink& link : links)
  {
    for (const auto& pair : link.Pairs)
    {
      linked[pair.first] = 1;
    }
  }
  for (int p = 0; p < np; ++p)
  {
    if (source[p] >= 0 && !linked[p])
    {
      throw InputError("the PeriodicSource array's point " + PointName(mesh, p) +
        " is in no periodic link: the points of a boundary piece (between corners, by the "
        "BoundaryCurve array) must all be images of one other piece's, one for one");
    }
  }
  return links;
}

GmshSummary WriteGmsh(const PlanarCellMesh& mesh, std::ostream& out)
{
  std::vector<BoundaryLoop> loops = FindBoundaryLoops(mesh);
  const std::vector<std::pair<std::uint64_t, int>> edgeNodes = EdgeNodes(mesh);
  const bool second = !edgeNodes.empty();
  const bool centres = second && mesh.SecondOrder[0][4] >= 0;
  const Regions regions = ReadRegions(mesh);
  const bool withRegions = !regions.Labels.empty();
  std::vector<char> onBoundary(mesh.Points.size(), 0);
  for (const auto& loop : loops)
  {
    for (const int p : loop.Nodes)
    {
      onBoundary[p] = 1;
    }
  }
  std::vector<char> interfaceEnd(withRegions ? mesh.Points.size() : 0, 0);
  for (const auto& e : regions.Interface)
  {
    interfaceEnd[e.From] = interfaceEnd[e.To] = 1;
  }
  const std::vector<CurvePiece> pieces = SplitLoops(mesh, loops, regions.EdgeRegion, interfaceEnd);
  std::vector<InterfacePiece> interfaces = ChainInterfaces(regions, onBoundary);
  const int numLoops = static_cast<int>(loops.size());
  const int numPieces = static_cast<int>(pieces.size());
  const int numCurves = numPieces + static_cast<int>(interfaces.size());
  const int numCells = static_cast<int>(mesh.Cells.size());
  const int numSurfaces = withRegions ? static_cast<int>(regions.Labels.size()) : 1;
  // The curves' physical groups follow the loops' (tags numLoops + 1, ...), in curve order; the
  // interfaces' follow the curves', by their regions.
  std::vector<int> curveIds;
  for (const CurvePiece& piece : pieces)
  {
    if (piece.Curve > 0)
    {
      curveIds.push_back(piece.Curve);
    }
  }
  std::sort(curveIds.begin(), curveIds.end());
  curveIds.erase(std::unique(curveIds.begin(), curveIds.end()), curveIds.end());
  auto curveTag = [&](int curve)
  {
    return numLoops + 1 +
      static_cast<int>(
        std::lower_bound(curveIds.begin(), curveIds.end(), curve) - curveIds.begin());
  };
  std::vector<std::pair<int, int>> interfaceIds;
  for (const InterfacePiece& piece : interfaces)
  {
    interfaceIds.emplace_back(piece.A, piece.B);
  }
  std::sort(interfaceIds.begin(), interfaceIds.end());
  interfaceIds.erase(std::unique(interfaceIds.begin(), interfaceIds.end()), interfaceIds.end());
  auto interfaceTag = [&](const InterfacePiece& piece)
  {
    return numLoops + static_cast<int>(curveIds.size()) + 1 +
      static_cast<int>(std::lower_bound(interfaceIds.begin(), interfaceIds.end(),
                         std::make_pair(piece.A, piece.B)) -
        interfaceIds.begin());
  };
  // Point entities: the loops' pieces' first nodes (1 ... numPieces), then the interfaces' ends
  // that are not among them.
  std::map<int, int> pointAt;
  std::vector<int> pointNodes;
  for (const CurvePiece& piece : pieces)
  {
    pointAt[loops[piece.Loop].Nodes[piece.First]] = piece.StartPoint;
    pointNodes.push_back(loops[piece.Loop].Nodes[piece.First]);
  }
  for (InterfacePiece& piece : interfaces)
  {
    for (const int node : { piece.Nodes.front(), piece.Nodes.back() })
    {
      if (pointAt.emplace(node, static_cast<int>(pointNodes.size()) + 1).second)
      {
        pointNodes.push_back(node);
      }
    }
    piece.StartPoint = pointAt[piece.Nodes.front()];
    piece.EndPoint = pointAt[piece.Nodes.back()];
  }
  const int numPoints = static_cast<int>(pointNodes.size());

  // Dense node tags in input order, over the points that cells use.
  std::vector<long long> tag(mesh.Points.size(), 0);
  for (const auto& cell : mesh.Cells)
  {
    for (int i = 0; i < CellSize(cell); ++i)
    {
      tag[cell[i]] = 1;
    }
  }
  for (const auto& extra : mesh.SecondOrder)
  {
    for (const int p : extra)
    {
      if (p >= 0)
      {
        tag[p] = 1;
      }
    }
  }
  long long numNodes = 0;
  for (auto& t : tag)
  {
    t = t ? ++numNodes : 0;
  }
  auto middle = [&](int a, int b)
  {
    return std::lower_bound(edgeNodes.begin(), edgeNodes.end(), std::make_pair(EdgeKey(a, b), -1))
      ->second;
  };
  std::vector<int> ids;
  // A piece's nodes, first to last (a closed piece's last is its first), in `ids`.
  auto pieceNodes = [&](int c) -> const std::vector<int>&
  {
    if (c > numPieces)
    {
      return interfaces[c - numPieces - 1].Nodes;
    }
    const CurvePiece& piece = pieces[c - 1];
    const auto& nodes = loops[piece.Loop].Nodes;
    ids.clear();
    for (size_t i = 0; i <= piece.Edges; ++i)
    {
      ids.push_back(nodes[(piece.First + i) % nodes.size()]);
    }
    return ids;
  };
  const std::vector<PeriodicLink> periodic = PeriodicLinks(mesh, pointNodes, numPieces,
    [&](int c)
    {
      const std::vector<int>& run = pieceNodes(c);
      std::vector<int> nodes{ run.front(), run.back() };
      nodes.insert(nodes.end(), run.begin() + 1, run.end() - 1);
      for (size_t i = 0; second && i + 1 < run.size(); ++i)
      {
        nodes.push_back(middle(run[i], run[i + 1]));
      }
      return nodes;
    });
  // Nodes on a curve entity or a point entity; the others are on their cells' surface.
  std::vector<char> onCurves = onBoundary;
  for (const auto& loop : loops)
  {
    for (size_t i = 0; second && i < loop.Nodes.size(); ++i)
    {
      onCurves[middle(loop.Nodes[i], loop.Nodes[(i + 1) % loop.Nodes.size()])] = 1;
    }
  }
  for (const auto& e : regions.Interface)
  {
    onCurves[e.From] = onCurves[e.To] = 1;
    if (second)
    {
      onCurves[middle(e.From, e.To)] = 1;
    }
  }
  // Per surface: its bounding box (over its cells' nodes, those on curves too) and its interior
  // nodes in input order (a node's surface is that of its cells).
  std::vector<int> surfaceOf(mesh.Points.size(), -1);
  std::vector<std::array<double, 6>> surfaceBox(
    numSurfaces, { INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY });
  for (int c = 0; c < numCells; ++c)
  {
    const int s = withRegions ? regions.OfCell[c] : 0;
    auto take = [&](int p)
    {
      surfaceOf[p] = s;
      for (int k = 0; k < 3; ++k)
      {
        surfaceBox[s][k] = std::min(surfaceBox[s][k], mesh.Points[p][k]);
        surfaceBox[s][k + 3] = std::max(surfaceBox[s][k + 3], mesh.Points[p][k]);
      }
    };
    for (int i = 0; i < CellSize(mesh.Cells[c]); ++i)
    {
      take(mesh.Cells[c][i]);
    }
    for (size_t i = 0; second && i < mesh.SecondOrder[c].size(); ++i)
    {
      if (mesh.SecondOrder[c][i] >= 0)
      {
        take(mesh.SecondOrder[c][i]);
      }
    }
  }
  std::vector<std::vector<int>> interior(numSurfaces);
  for (size_t p = 0; p < mesh.Points.size(); ++p)
  {
    if (tag[p] && !onCurves[p])
    {
      interior[surfaceOf[p]].push_back(static_cast<int>(p));
    }
  }
  GmshSummary summary;
  summary.Nodes = static_cast<int>(numNodes);
  for (const auto& cell : mesh.Cells)
  {
    ++(CellSize(cell) == 4 ? summary.Quads : summary.Triangles);
  }
  long long numLines = 0;
  for (const auto& loop : loops)
  {
    summary.LoopEdges.push_back(static_cast<int>(loop.Nodes.size()));
    numLines += static_cast<long long>(loop.Nodes.size());
  }
  summary.CurveEdges.assign(curveIds.size(), 0);
  for (const CurvePiece& piece : pieces)
  {
    if (piece.Curve > 0)
    {
      summary.CurveEdges[curveTag(piece.Curve) - numLoops - 1] += static_cast<int>(piece.Edges);
    }
  }
  summary.Curves = curveIds;
  summary.Regions = regions.Labels;
  summary.InterfaceEdges.assign(interfaceIds.size(), 0);
  for (const auto& [a, b] : interfaceIds)
  {
    summary.Interfaces.push_back({ regions.Labels[a], regions.Labels[b] });
  }
  for (const InterfacePiece& piece : interfaces)
  {
    const int edges = static_cast<int>(piece.Nodes.size()) - 1;
    summary
      .InterfaceEdges[interfaceTag(piece) - numLoops - static_cast<int>(curveIds.size()) - 1] +=
      edges;
    numLines += edges;
  }

  out << "$MeshFormat\n";
  Row(out, "4.1", 0, 8);
  out << "$EndMeshFormat\n";

  out << "$PhysicalNames\n";
  Row(out, numLoops + static_cast<int>(curveIds.size() + interfaceIds.size()) + numSurfaces);
  for (int k = 1; k <= numLoops; ++k)
  {
    Row(out, 1, k, "\"boundary_" + std::to_string(k) + "\"");
  }
  for (const int c : curveIds)
  {
    Row(out, 1, curveTag(c), "\"curve_" + std::to_string(c) + "\"");
  }
  for (size_t i = 0; i < interfaceIds.size(); ++i)
  {
    Row(out, 1, numLoops + static_cast<int>(curveIds.size() + i) + 1,
      "\"interface_" + std::to_string(regions.Labels[interfaceIds[i].first]) + "_" +
        std::to_string(regions.Labels[interfaceIds[i].second]) + "\"");
  }
  if (withRegions)
  {
    for (int s = 0; s < numSurfaces; ++s)
    {
      Row(out, 2, s + 1, "\"region_" + std::to_string(regions.Labels[s]) + "\"");
    }
  }
  else
  {
    Row(out, 2, 1, "\"domain\"");
  }
  out << "$EndPhysicalNames\n";

  // Entities: points, curves, surfaces (tag, position or bounding box, physical groups, boundary).
  out << "$Entities\n";
  Row(out, numPoints, numCurves, numSurfaces, 0);
  for (int p = 0; p < numPoints; ++p)
  {
    const auto& x = mesh.Points[pointNodes[p]];
    Row(out, p + 1, x[0], x[1], x[2], 0);
  }
  for (int c = 1; c <= numCurves; ++c)
  {
    const std::vector<int>& nodes = pieceNodes(c);
    std::vector<int> withMiddles = nodes;
    for (size_t i = 0; second && i + 1 < nodes.size(); ++i)
    {
      withMiddles.push_back(middle(nodes[i], nodes[i + 1]));
    }
    const auto b = Bounds(mesh, withMiddles);
    if (c > numPieces)
    {
      const InterfacePiece& piece = interfaces[c - numPieces - 1];
      Row(out, c, b[0], b[1], b[2], b[3], b[4], b[5], 1, interfaceTag(piece), 2, piece.StartPoint,
        -piece.EndPoint);
      continue;
    }
    const CurvePiece& piece = pieces[c - 1];
    if (piece.Curve > 0)
    {
      Row(out, c, b[0], b[1], b[2], b[3], b[4], b[5], 2, piece.Loop + 1, curveTag(piece.Curve), 2,
        piece.StartPoint, -piece.EndPoint);
    }
    else
    {
      Row(out, c, b[0], b[1], b[2], b[3], b[4], b[5], 1, piece.Loop + 1, 2, piece.StartPoint,
        -piece.EndPoint);
    }
  }
  // A surface: its loops' pieces (with it), the interfaces with it on their left (with it) and on
  // their right (against it).
  for (int s = 0; s < numSurfaces; ++s)
  {
    std::vector<int> bounding;
    for (int c = 1; c <= numPieces; ++c)
    {
      if (pieces[c - 1].Region == s)
      {
        bounding.push_back(c);
      }
    }
    for (size_t i = 0; i < interfaces.size(); ++i)
    {
      const int c = numPieces + static_cast<int>(i) + 1;
      if (interfaces[i].A == s || interfaces[i].B == s)
      {
        bounding.push_back(interfaces[i].A == s ? c : -c);
      }
    }
    const auto& b = surfaceBox[s];
    Put(out, s + 1);
    for (double v : b)
    {
      out << ' ';
      Put(out, v);
    }
    out << " 1 ";
    Put(out, s + 1);
    out << ' ';
    Put(out, bounding.size());
    for (const int c : bounding)
    {
      out << ' ';
      Put(out, c);
    }
    out << '\n';
  }
  out << "$EndEntities\n";

  // Nodes: points, then curves, then the surfaces (per entity block: the tags, then coordinates).
  auto nodeBlock = [&](int dim, int entity, const int* ids, size_t n)
  {
    Row(out, dim, entity, 0, n);
    for (size_t i = 0; i < n; ++i)
    {
      Row(out, tag[ids[i]]);
    }
    for (size_t i = 0; i < n; ++i)
    {
      const auto& x = mesh.Points[ids[i]];
      Row(out, x[0], x[1], x[2]);
    }
  };
  int surfaceBlocks = 0;
  for (const auto& nodes : interior)
  {
    surfaceBlocks += nodes.empty() ? 0 : 1;
  }
  out << "$Nodes\n";
  Row(out, numPoints + numCurves + surfaceBlocks, numNodes, 1, numNodes);
  for (int p = 0; p < numPoints; ++p)
  {
    nodeBlock(0, p + 1, &pointNodes[p], 1);
  }
  // A curve's nodes but its first and last (on point entities); a closed curve's last is its first.
  std::vector<int> onCurve;
  for (int c = 1; c <= numCurves; ++c)
  {
    const std::vector<int>& nodes = pieceNodes(c);
    onCurve.assign(nodes.begin() + 1, nodes.end() - 1);
    for (size_t i = 0; second && i + 1 < nodes.size(); ++i)
    {
      onCurve.push_back(middle(nodes[i], nodes[i + 1]));
    }
    nodeBlock(1, c, onCurve.data(), onCurve.size());
  }
  for (int s = 0; s < numSurfaces; ++s)
  {
    if (!interior[s].empty())
    {
      nodeBlock(2, s + 1, interior[s].data(), interior[s].size());
    }
  }
  out << "$EndNodes\n";

  // Elements: cell c has tag c + 1; the lines follow, curve by curve (the loops', then the
  // interfaces'); the cells by surface, quads first.
  std::vector<std::array<int, 2>> cellCounts(numSurfaces, { 0, 0 }); // quads, triangles
  for (int c = 0; c < numCells; ++c)
  {
    ++cellCounts[withRegions ? regions.OfCell[c] : 0][CellSize(mesh.Cells[c]) == 4 ? 0 : 1];
  }
  int cellBlocks = 0;
  for (const auto& counts : cellCounts)
  {
    cellBlocks += (counts[0] > 0 ? 1 : 0) + (counts[1] > 0 ? 1 : 0);
  }
  const long long numElements = numCells + numLines;
  out << "$Elements\n";
  Row(out, numCurves + cellBlocks, numElements, 1, numElements);
  long long lineTag = numCells;
  for (int c = 1; c <= numCurves; ++c)
  {
    const std::vector<int>& nodes = pieceNodes(c);
    Row(out, 1, c, second ? 8 : 1, nodes.size() - 1);
    for (size_t i = 0; i + 1 < nodes.size(); ++i)
    {
      if (second)
      {
        Row(out, ++lineTag, tag[nodes[i]], tag[nodes[i + 1]], tag[middle(nodes[i], nodes[i + 1])]);
      }
      else
      {
        Row(out, ++lineTag, tag[nodes[i]], tag[nodes[i + 1]]);
      }
    }
  }
  for (int s = 0; s < numSurfaces; ++s)
  {
    for (int size : { 4, 3 })
    {
      const int count = cellCounts[s][size == 4 ? 0 : 1];
      if (count == 0)
      {
        continue;
      }
      Row(out, 2, s + 1, size == 3 ? 2 : (!second ? 3 : (centres ? 10 : 16)), count);
      for (int c = 0; c < numCells; ++c)
      {
        const auto& cell = mesh.Cells[c];
        if (withRegions && regions.OfCell[c] != s)
        {
          continue;
        }
        if (size == 4 && CellSize(cell) == 4 && second)
        {
          const auto& e = mesh.SecondOrder[c];
          Put(out, c + 1);
          for (const int p : { cell[0], cell[1], cell[2], cell[3], e[0], e[1], e[2], e[3] })
          {
            out << ' ';
            Put(out, tag[p]);
          }
          if (centres)
          {
            out << ' ';
            Put(out, tag[e[4]]);
          }
          out << '\n';
        }
        else if (size == 4 && CellSize(cell) == 4)
        {
          Row(out, c + 1, tag[cell[0]], tag[cell[1]], tag[cell[2]], tag[cell[3]]);
        }
        else if (size == 3 && CellSize(cell) == 3)
        {
          Row(out, c + 1, tag[cell[0]], tag[cell[1]], tag[cell[2]]);
        }
      }
    }
  }
  out << "$EndElements\n";

  if (!periodic.empty())
  {
    out << "$Periodic\n";
    Row(out, periodic.size());
    for (const PeriodicLink& link : periodic)
    {
      Row(out, link.Dim, link.Tag, link.Master);
      // By rows: [C -S 0 Tx; S C 0 Ty; 0 0 1 Tz; 0 0 0 1] (no "-0" for a translation).
      const Rigid& m = link.Map;
      Row(out, 16, m.C, m.S == 0.0 ? 0.0 : -m.S, 0, m.T[0], m.S, m.C, 0, m.T[1], 0, 0, 1, m.T[2], 0,
        0, 0, 1);
      Row(out, link.Pairs.size());
      for (const auto& [image, source] : link.Pairs)
      {
        Row(out, tag[image], tag[source]);
      }
    }
    out << "$EndPeriodic\n";
  }
  summary.PeriodicLinks = static_cast<int>(periodic.size());
  return summary;
}
}
