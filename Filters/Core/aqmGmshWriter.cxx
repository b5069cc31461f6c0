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
std::vector<int> BoundaryNext(const PlanarCellMesh& mesh)
{
  struct Use
  {
    std::uint64_t Key; ///< smaller index in the high half, larger in the low half
    int Cell;
    bool Forward; ///< the cell runs from the smaller index to the larger
  };
  std::vector<Use> uses;
  uses.reserve(mesh.Cells.size() * 4);
  for (size_t c = 0; c < mesh.Cells.size(); ++c)
  {
    const auto& cell = mesh.Cells[c];
    const int n = CellSize(cell);
    for (int i = 0; i < n; ++i)
    {
      const int a = cell[i], b = cell[(i + 1) % n];
      uses.push_back({ EdgeKey(a, b), static_cast<int>(c), a < b });
    }
  }
  std::sort(uses.begin(), uses.end(),
    [](const Use& u, const Use& v) { return u.Key != v.Key ? u.Key < v.Key : u.Cell < v.Cell; });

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
    if (j - i == 2 && uses[i].Forward == uses[i + 1].Forward)
    {
      throw InputError(edge + " runs the same way in cells " + std::to_string(uses[i].Cell) +
        " and " + std::to_string(uses[i + 1].Cell) + " (overlapping or inconsistently oriented)");
    }
    if (j - i == 1)
    {
      const int from = uses[i].Forward ? lo : hi;
      const int to = uses[i].Forward ? hi : lo;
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
/// A run of a loop's boundary edges on one curve: the edges from the loop's node First (after
/// the loop is turned to start at a curve's first node) to First + Edges (mod the loop's size).
struct CurvePiece
{
  int Loop = 0;     ///< 0-based, in file order
  size_t First = 0; ///< index in the turned loop's nodes
  size_t Edges = 0;
  int Curve = 0;    ///< the BoundaryCurve value (0: none given)
  int EndPoint = 0; ///< point entity at its last node (its own start for a closed piece)
  int StartPoint = 0;
};

/// The pieces of every loop (turned in place to start at a piece's first node), and their point
/// entities 1, 2, ... at the pieces' first nodes. Without curves, a loop is one closed piece from
/// its smallest node, as before curves were written.
std::vector<CurvePiece> SplitLoops(const PlanarCellMesh& mesh, std::vector<BoundaryLoop>& loops)
{
  std::vector<CurvePiece> pieces;
  const bool curves = !mesh.BoundaryCurve.empty();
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
    std::vector<size_t> starts;
    for (size_t i = 0; i < n && curves; ++i)
    {
      if (curveAt(i) < 0)
      {
        throw InputError("the BoundaryCurve array is " + std::to_string(curveAt(i)) +
          ", not a curve number (>= 0), at the boundary " + PointName(mesh, nodes[i]));
      }
      if (curveAt(i) != curveAt(i + n - 1))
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
      piece.StartPoint = ++point;
      piece.EndPoint = j + 1 < starts.size() ? point + 1 : firstPoint;
      pieces.push_back(piece);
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

GmshSummary WriteGmsh(const PlanarCellMesh& mesh, std::ostream& out)
{
  std::vector<BoundaryLoop> loops = FindBoundaryLoops(mesh);
  const std::vector<std::pair<std::uint64_t, int>> edgeNodes = EdgeNodes(mesh);
  const bool second = !edgeNodes.empty();
  const bool centres = second && mesh.SecondOrder[0][4] >= 0;
  const std::vector<CurvePiece> pieces = SplitLoops(mesh, loops);
  const int numLoops = static_cast<int>(loops.size());
  const int numPieces = static_cast<int>(pieces.size());
  const int numCells = static_cast<int>(mesh.Cells.size());
  // The curves' physical groups follow the loops' (tags numLoops + 1, ...), in curve order.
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
  std::vector<char> onBoundary(mesh.Points.size(), 0);
  auto middle = [&](int a, int b)
  {
    return std::lower_bound(edgeNodes.begin(), edgeNodes.end(), std::make_pair(EdgeKey(a, b), -1))
      ->second;
  };
  for (const auto& loop : loops)
  {
    for (size_t i = 0; i < loop.Nodes.size(); ++i)
    {
      onBoundary[loop.Nodes[i]] = 1;
      if (second)
      {
        onBoundary[middle(loop.Nodes[i], loop.Nodes[(i + 1) % loop.Nodes.size()])] = 1;
      }
    }
  }
  std::vector<int> interior, used;
  for (size_t p = 0; p < mesh.Points.size(); ++p)
  {
    if (tag[p])
    {
      used.push_back(static_cast<int>(p));
      if (!onBoundary[p])
      {
        interior.push_back(static_cast<int>(p));
      }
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

  out << "$MeshFormat\n";
  Row(out, "4.1", 0, 8);
  out << "$EndMeshFormat\n";

  out << "$PhysicalNames\n";
  Row(out, numLoops + static_cast<int>(curveIds.size()) + 1);
  for (int k = 1; k <= numLoops; ++k)
  {
    Row(out, 1, k, "\"boundary_" + std::to_string(k) + "\"");
  }
  for (const int c : curveIds)
  {
    Row(out, 1, curveTag(c), "\"curve_" + std::to_string(c) + "\"");
  }
  Row(out, 2, 1, "\"domain\"");
  out << "$EndPhysicalNames\n";

  // Entities: points, curves, surfaces (tag, position or bounding box, physical groups, boundary).
  out << "$Entities\n";
  Row(out, numPieces, numPieces, 1, 0);
  for (const CurvePiece& piece : pieces)
  {
    const auto& x = mesh.Points[loops[piece.Loop].Nodes[piece.First]];
    Row(out, piece.StartPoint, x[0], x[1], x[2], 0);
  }
  std::vector<int> ids;
  // A piece's nodes, first to last (a closed piece's last is its first), in `ids`.
  auto pieceNodes = [&](const CurvePiece& piece) -> const std::vector<int>&
  {
    const auto& nodes = loops[piece.Loop].Nodes;
    ids.clear();
    for (size_t i = 0; i <= piece.Edges; ++i)
    {
      ids.push_back(nodes[(piece.First + i) % nodes.size()]);
    }
    return ids;
  };
  for (int c = 1; c <= numPieces; ++c)
  {
    const CurvePiece& piece = pieces[c - 1];
    std::vector<int> withMiddles = pieceNodes(piece);
    for (size_t i = 0; second && i + 1 < ids.size(); ++i)
    {
      withMiddles.push_back(middle(ids[i], ids[i + 1]));
    }
    const auto b = Bounds(mesh, withMiddles);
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
  const auto b = Bounds(mesh, used);
  Put(out, 1);
  for (double v : b)
  {
    out << ' ';
    Put(out, v);
  }
  out << " 1 1 ";
  Put(out, numPieces);
  for (int c = 1; c <= numPieces; ++c)
  {
    out << ' ';
    Put(out, c);
  }
  out << "\n$EndEntities\n";

  // Nodes: points, then curves, then the surface (per entity block: the tags, then coordinates).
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
  out << "$Nodes\n";
  Row(out, 2 * numPieces + (interior.empty() ? 0 : 1), numNodes, 1, numNodes);
  for (const CurvePiece& piece : pieces)
  {
    nodeBlock(0, piece.StartPoint, &loops[piece.Loop].Nodes[piece.First], 1);
  }
  // A curve's nodes but its first and last (on point entities); a closed curve's last is its first.
  std::vector<int> onCurve;
  for (int c = 1; c <= numPieces; ++c)
  {
    const std::vector<int>& nodes = pieceNodes(pieces[c - 1]);
    onCurve.assign(nodes.begin() + 1, nodes.end() - 1);
    for (size_t i = 0; second && i + 1 < nodes.size(); ++i)
    {
      onCurve.push_back(middle(nodes[i], nodes[i + 1]));
    }
    nodeBlock(1, c, onCurve.data(), onCurve.size());
  }
  if (!interior.empty())
  {
    nodeBlock(2, 1, interior.data(), interior.size());
  }
  out << "$EndNodes\n";

  // Elements: cell c has tag c + 1; the lines follow, curve by curve.
  const int cellBlocks = (summary.Quads > 0 ? 1 : 0) + (summary.Triangles > 0 ? 1 : 0);
  const long long numElements = numCells + numLines;
  out << "$Elements\n";
  Row(out, numPieces + cellBlocks, numElements, 1, numElements);
  long long lineTag = numCells;
  for (int c = 1; c <= numPieces; ++c)
  {
    const std::vector<int>& nodes = pieceNodes(pieces[c - 1]);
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
  for (int size : { 4, 3 })
  {
    const int count = size == 4 ? summary.Quads : summary.Triangles;
    if (count == 0)
    {
      continue;
    }
    Row(out, 2, 1, size == 3 ? 2 : (!second ? 3 : (centres ? 10 : 16)), count);
    for (int c = 0; c < numCells; ++c)
    {
      const auto& cell = mesh.Cells[c];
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
  out << "$EndElements\n";
  return summary;
}
}
