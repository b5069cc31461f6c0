#include "aqmQuadConversion.h"

#include "aqmEdgeKey.h"
#include "aqmPredicates.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <tuple>
#include <unordered_map>

namespace aqm
{
double DirectionScore(const std::array<Vec2, 4>& quad, const std::function<Metric(Vec2)>& metric)
{
  double sum = 0.0;
  for (int j = 0; j < 4; ++j)
  {
    const Vec2 p = quad[j], q = quad[(j + 1) % 4];
    const Vec2 d = q - p;
    const double len = Norm(d);
    if (len == 0.0)
    {
      return -1.0;
    }
    const Frame f = Decompose(metric(0.5 * (p + q)));
    const double c = std::fabs(Dot(d, f.e1)) / len;
    sum += c >= M_SQRT1_2 ? f.Aspect() * c : std::sqrt(std::max(0.0, 1.0 - c * c));
  }
  return 0.25 * sum;
}

namespace
{
/// The index k of t's edge shared with the neighbour u.
int EdgeTo(const Triangulation::Triangle& t, int u)
{
  for (int k = 0; k < 3; ++k)
  {
    if (t.N[k] == u)
    {
      return k;
    }
  }
  return -1;
}

/// Beyond the paper: the degrees of the nodes in the quad-dominant mesh a matching makes. A node's
/// degree there is its degree in the triangulation less the number of merged pairs whose shared
/// edge (the deleted diagonal) ends at it; the split keeps it, so every interior node of degree
/// other than 4 is an irregular vertex of the final mesh (as is every leftover triangle's centre).
class NodeDegrees
{
public:
  NodeDegrees(const std::vector<Triangulation::Triangle>& triangles, const std::vector<int>& mate)
    : Triangles(triangles)
  {
    int np = 0;
    for (const auto& t : triangles)
    {
      for (int v : t.V)
      {
        np = std::max(np, v + 1);
      }
    }
    this->Degree.assign(np, 0);
    this->Interior.assign(np, 1);
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int u = triangles[t].N[k];
        const int a = triangles[t].V[(k + 1) % 3], b = triangles[t].V[(k + 2) % 3];
        if (u < 0 || triangles[t].Constrained[k])
        {
          this->Interior[a] = this->Interior[b] = 0;
        }
        if (u < 0 || u > static_cast<int>(t))
        {
          ++this->Degree[a];
          ++this->Degree[b];
        }
      }
    }
    for (size_t t = 0; t < triangles.size(); ++t)
    {
      if (mate[t] > static_cast<int>(t))
      {
        this->Change(static_cast<int>(t), mate[t], -1);
      }
    }
  }

  /// Adds `by` to the degrees of the ends of the edge shared by neighbours t and u.
  void Change(int t, int u, int by)
  {
    const auto& x = this->Triangles[t];
    const int k = EdgeTo(x, u);
    this->Degree[x.V[(k + 1) % 3]] += by;
    this->Degree[x.V[(k + 2) % 3]] += by;
  }

  /// The change in the number of irregular interior nodes (degree other than 4) when t pairs with
  /// its neighbour u and u's mate w is left over (the degrees are left as they were). Only the
  /// ends of the two shared edges change, all corners of u.
  int MoveChange(int t, int u, int w)
  {
    const auto irregular = [this, u]()
    {
      int n = 0;
      for (int v : this->Triangles[u].V)
      {
        n += this->Interior[v] && this->Degree[v] != 4;
      }
      return n;
    };
    const int before = irregular();
    this->Change(t, u, -1);
    this->Change(u, w, +1);
    const int after = irregular();
    this->Change(t, u, +1);
    this->Change(u, w, -1);
    return after - before;
  }

private:
  const std::vector<Triangulation::Triangle>& Triangles;
  std::vector<int> Degree;
  std::vector<char> Interior;
};

/// Grows the matching along augmenting paths: from a free triangle, alternately a candidate edge
/// to a neighbour and that neighbour's matched edge to its mate, until a second free triangle is
/// reached (breadth first, at most `depth` candidate edges, so the shortest path); re-pairing along
/// the path merges two more triangles into a quad each time. Deterministic: free triangles in index
/// order, neighbours in edge order.
/// With `scores` (the score of each candidate edge, 3 t + k), a path is taken only when the scores
/// of the pairs it makes, minus those of the pairs it breaks, plus triangleCost for each of its
/// two ends (triangles that become parts of quads), are positive.
void AugmentMatching(const std::vector<Triangulation::Triangle>& triangles, std::vector<int>& mate,
  const std::vector<char>& admissible, int depth, const std::vector<double>* scores = nullptr,
  double triangleCost = 0.0)
{
  const int nt = static_cast<int>(triangles.size());
  std::vector<int> parent(nt, -1), level(nt, -1), touched;
  for (int root = 0; root < nt; ++root)
  {
    if (mate[root] >= 0)
    {
      continue;
    }
    // BFS over "outer" triangles (the root, and mates reached through a candidate edge).
    for (int t : touched)
    {
      parent[t] = level[t] = -1;
    }
    touched.assign(1, root);
    level[root] = 0;
    std::vector<int> frontier{ root };
    int found = -1, via = -1;
    for (int d = 0; d < depth && found < 0 && !frontier.empty(); ++d)
    {
      std::vector<int> next;
      for (int t : frontier)
      {
        for (int k = 0; k < 3 && found < 0; ++k)
        {
          const int u = triangles[t].N[k];
          if (u < 0 || !admissible[3 * t + k] || u == mate[t] || level[u] >= 0)
          {
            continue;
          }
          if (mate[u] < 0)
          {
            found = u;
            via = t;
            break;
          }
          const int w = mate[u];
          if (level[w] >= 0)
          {
            continue;
          }
          // u is "inner", reached from t; w = mate(u) is outer, one level deeper.
          level[u] = level[w] = d + 1;
          parent[u] = t;
          parent[w] = u;
          touched.push_back(u);
          touched.push_back(w);
          next.push_back(w);
        }
        if (found >= 0)
        {
          break;
        }
      }
      frontier.swap(next);
    }
    if (found < 0)
    {
      continue;
    }
    if (scores)
    {
      auto score = [&](int x, int y) { return (*scores)[3 * x + EdgeTo(triangles[x], y)]; };
      double gain = 2.0 * triangleCost;
      for (int a = found, b = via;;)
      {
        gain += score(a, b);
        const int nextInner = b == root ? -1 : parent[b];
        if (nextInner < 0)
        {
          break;
        }
        gain -= score(b, nextInner);
        a = nextInner;
        b = parent[nextInner];
      }
      if (!(gain > 0.0))
      {
        continue;
      }
    }
    // Flip the path: found - via, then each (inner u, its parent) pair, back to the root.
    touched.push_back(found);
    int a = found, b = via;
    while (true)
    {
      const int nextInner = b == root ? -1 : parent[b];
      mate[a] = b;
      mate[b] = a;
      if (nextInner < 0)
      {
        break;
      }
      a = nextInner;
      b = parent[nextInner];
    }
  }
}

/// The lowest score of a quad a triangle move makes. Without it, a move on fig11 (sizes x0.7, seed
/// 9) made a quad of metric score 0.23 (a square turned 25 degrees from the metric's axes) whose
/// split gave the worst metric scaled Jacobian, 0.31, of 180 meshes (0.39 with it, as without the
/// moves); rect30 keeps fewer of its moves (irregular vertices 5.5 to 6.2%).
constexpr double MinimumMoveScore = 0.25;

/// Beyond the paper, a topological clean-up of the matching: a leftover triangle t moves across a
/// neighbouring quad (u, w) by pairing with u and leaving w over, when that gains: the score of
/// (t, u) less that of (u, w), less valenceCost for each irregular interior node it makes (plus for
/// each it removes), and (t, u) scores at least MinimumMoveScore. Each triangle takes its best
/// move; sweeps repeat until no move gains (every move raises the total, so this ends; at most
/// `sweeps`). Moving triangles is also what lets two of them meet: the augmenting paths run again
/// after it. Returns the number of moves.
int MigrateTriangles(const std::vector<Triangulation::Triangle>& triangles, std::vector<int>& mate,
  const std::vector<char>& admissible, const std::vector<double>& scores, NodeDegrees& degrees,
  double valenceCost, int sweeps)
{
  const int nt = static_cast<int>(triangles.size());
  auto score = [&](int x, int y) { return scores[3 * x + EdgeTo(triangles[x], y)]; };
  int moves = 0;
  for (int sweep = 0; sweep < sweeps; ++sweep)
  {
    int made = 0;
    for (int t = 0; t < nt; ++t)
    {
      if (mate[t] >= 0)
      {
        continue;
      }
      double best = 0.0;
      int bestU = -1;
      for (int k = 0; k < 3; ++k)
      {
        const int u = triangles[t].N[k];
        if (u < 0 || !admissible[3 * t + k] || mate[u] < 0 || score(t, u) < MinimumMoveScore)
        {
          continue; // two leftover triangles side by side are the augmenting paths' work
        }
        const int w = mate[u];
        const double gain = score(t, u) - score(u, w) - valenceCost * degrees.MoveChange(t, u, w);
        if (gain > best)
        {
          best = gain;
          bestU = u;
        }
      }
      if (bestU >= 0)
      {
        const int w = mate[bestU];
        degrees.Change(bestU, w, +1);
        degrees.Change(t, bestU, -1);
        mate[w] = -1;
        mate[t] = bestU;
        mate[bestU] = t;
        ++made;
      }
    }
    moves += made;
    if (made == 0)
    {
      break;
    }
  }
  return moves;
}

/// Smallest sine, in metric space, of a merged quad's corner between two boundary edges.
constexpr double MinimumBoundaryCornerSine = 0.7;

/// True when the boundary is a segment of t or u: outside (no neighbour) or constrained.
bool OnBoundary(const Triangulation::Triangle& t, int k)
{
  return t.N[k] < 0 || t.Constrained[k];
}

/// A corner of the quad x between two boundary edges (side[j] true when the side from x[j] to
/// x[j + 1] is on the boundary) is where the node keeps a single element, and the split then
/// makes its angle flatter still (its boundary midpoints move onto the input boundary). Such a
/// corner must be far from flat: metric sine, with the metric at the quad's centre, at least
/// MinimumBoundaryCornerSine (45 to 135 degrees).
bool BoundaryCornersFit(
  const std::array<Vec2, 4>& x, const bool side[4], const std::function<Metric(Vec2)>& metric)
{
  Frame f;
  bool decomposed = false;
  for (int j = 0; j < 4; ++j)
  {
    if (side[(j + 3) % 4] && side[j])
    {
      if (!decomposed)
      {
        f = Decompose(metric(0.25 * (x[0] + x[1] + x[2] + x[3])));
        decomposed = true;
      }
      const Vec2 p = f.ToUnit(x[(j + 3) % 4] - x[j]), q = f.ToUnit(x[(j + 1) % 4] - x[j]);
      if (Cross(q, p) < MinimumBoundaryCornerSine * Norm(p) * Norm(q))
      {
        return false;
      }
    }
  }
  return true;
}

/// The same for the quad x = (a, b, d, c) merged from t = (a, b, c) and its neighbour u across
/// the edge opposite a.
bool BoundaryCornersFit(const Triangulation::Triangle& t, int k, const Triangulation::Triangle& u,
  const std::array<Vec2, 4>& x, const std::function<Metric(Vec2)>& metric)
{
  const int b = t.V[(k + 1) % 3], c = t.V[(k + 2) % 3];
  int ub = -1, uc = -1; // u's edges opposite b (d-c) and opposite c (b-d)
  for (int j = 0; j < 3; ++j)
  {
    ub = u.V[j] == b ? j : ub;
    uc = u.V[j] == c ? j : uc;
  }
  // Quad sides: a-b, b-d, d-c, c-a.
  const bool side[4] = { OnBoundary(t, (k + 2) % 3), OnBoundary(u, uc), OnBoundary(u, ub),
    OnBoundary(t, (k + 1) % 3) };
  return BoundaryCornersFit(x, side, metric);
}

/// Smallest sine of a corner, in metric space, of a quad worth merging (corners of 17 to 163
/// degrees).
constexpr double MinimumMergeSine = 0.3;
}

namespace
{
/// MetricScore without its limit on the corners; `sine` receives the smallest corner sine.
double MetricShape(
  const std::array<Vec2, 4>& quad, const std::function<Metric(Vec2)>& metric, double& sine)
{
  const Vec2 c = 0.25 * (quad[0] + quad[1] + quad[2] + quad[3]);
  const Frame f = Decompose(metric(c));
  Vec2 u[4];
  for (int j = 0; j < 4; ++j)
  {
    u[j] = f.ToUnit(quad[j] - c);
  }
  sine = MinCornerSine(u, 4);
  double deviation = 0.0;
  for (int j = 0; j < 4; ++j)
  {
    const Vec2 b = u[(j + 1) % 4] - u[j];
    const double angle = std::atan2(std::fabs(b.y), std::fabs(b.x)) * 180.0 / M_PI;
    deviation += 0.25 * std::min(angle, 90.0 - angle);
  }
  return sine * (1.0 - deviation / 45.0);
}
}

double MetricScore(const std::array<Vec2, 4>& quad, const std::function<Metric(Vec2)>& metric)
{
  double sine;
  const double score = MetricShape(quad, metric, sine);
  // A quad with a nearly flat (or nearly closed) corner is worse than its two triangles, which the
  // split turns into six quads with the angle shared: not a candidate.
  return sine < MinimumMergeSine ? -1.0 : score;
}

MixedMesh MergeTriangles(const std::vector<Vec2>& points,
  const std::vector<Triangulation::Triangle>& triangles, const std::function<Metric(Vec2)>& metric,
  MergeScore scoreKind, int augmentDepth, double triangleCost, double valenceCost)
{
  // Candidates: (score, triangle, edge), the best first; ties broken by the indices
  // (deterministic).
  using Candidate = std::tuple<double, int, int>;
  auto worse = [](const Candidate& a, const Candidate& b)
  {
    if (std::get<0>(a) != std::get<0>(b))
    {
      return std::get<0>(a) < std::get<0>(b);
    }
    return std::make_pair(std::get<1>(a), std::get<2>(a)) >
      std::make_pair(std::get<1>(b), std::get<2>(b));
  };
  std::priority_queue<Candidate, std::vector<Candidate>, decltype(worse)> queue(worse);
  auto quadOf = [&](int t, int k, std::array<int, 4>& q)
  {
    const auto& tv = triangles[t].V;
    const int u = triangles[t].N[k];
    const int a = tv[k], b = tv[(k + 1) % 3], c = tv[(k + 2) % 3];
    const auto& uv = triangles[u].V;
    int d = -1;
    for (int v : uv)
    {
      if (v != b && v != c)
      {
        d = v;
      }
    }
    q = { { a, b, d, c } };
    for (int j = 0; j < 4; ++j)
    {
      if (Orient2D(points[q[(j + 3) % 4]], points[q[j]], points[q[(j + 1) % 4]]) <= 0)
      {
        return false;
      }
    }
    return true;
  };
  // admissible[3 t + k]: the merge of t with its neighbour across edge k is a candidate.
  std::vector<char> admissible(3 * triangles.size(), 0);
  std::vector<double> pairScore(3 * triangles.size(), 0.0);
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int u = triangles[t].N[k];
      if (u <= static_cast<int>(t) || triangles[t].Constrained[k])
      {
        continue;
      }
      std::array<int, 4> q;
      if (quadOf(static_cast<int>(t), k, q))
      {
        const std::array<Vec2, 4> x{ { points[q[0]], points[q[1]], points[q[2]], points[q[3]] } };
        double score =
          scoreKind == MergeScore::Paper ? DirectionScore(x, metric) : MetricScore(x, metric);
        if (scoreKind == MergeScore::Metric &&
          !BoundaryCornersFit(triangles[t], k, triangles[u], x, metric))
        {
          score = -1.0;
        }
        if (score >= 0.0)
        {
          queue.emplace(score, static_cast<int>(t), k);
          const int back = 3 * u + EdgeTo(triangles[u], static_cast<int>(t));
          admissible[3 * t + k] = admissible[back] = 1;
          pairScore[3 * t + k] = pairScore[back] = score;
        }
      }
    }
  }
  // The greedy matching: mate[t] is the triangle merged with t, or -1.
  const int nt = static_cast<int>(triangles.size());
  std::vector<int> mate(nt, -1);
  while (!queue.empty())
  {
    const auto [score, t, k] = queue.top();
    queue.pop();
    const int u = triangles[t].N[k];
    if (mate[t] >= 0 || mate[u] >= 0)
    {
      continue;
    }
    mate[t] = u;
    mate[u] = t;
  }
  if (augmentDepth > 0)
  {
    AugmentMatching(triangles, mate, admissible, augmentDepth,
      triangleCost >= 0.0 ? &pairScore : nullptr, triangleCost);
  }
  if (valenceCost > 0.0)
  {
    NodeDegrees degrees(triangles, mate);
    if (MigrateTriangles(triangles, mate, admissible, pairScore, degrees, valenceCost, 20) > 0 &&
      augmentDepth > 0)
    {
      AugmentMatching(triangles, mate, admissible, augmentDepth,
        triangleCost >= 0.0 ? &pairScore : nullptr, triangleCost);
    }
  }

  MixedMesh out;
  out.Points = points;
  for (int t = 0; t < nt; ++t)
  {
    if (mate[t] < 0)
    {
      out.Triangles.push_back(triangles[t].V);
    }
    else if (mate[t] > t)
    {
      const int k = EdgeTo(triangles[t], mate[t]);
      std::array<int, 4> q;
      quadOf(t, k, q);
      out.Quads.push_back(q);
    }
  }
  return out;
}

namespace
{
/// The quad-dominant mesh with its edges and node degrees, for local recuts.
class ElementMesh
{
public:
  explicit ElementMesh(const MixedMesh& mesh)
    : Degree(mesh.Points.size(), 0)
  {
    for (const auto& q : mesh.Quads)
    {
      this->Add({ q[0], q[1], q[2], q[3] });
    }
    for (const auto& t : mesh.Triangles)
    {
      this->Add({ t[0], t[1], t[2] });
    }
    // The boundary of the quad-dominant mesh, which recuts keep.
    this->BoundaryNode.assign(mesh.Points.size(), 0);
    for (const auto& [key, pair] : this->Edges)
    {
      if (pair[1] < 0)
      {
        this->BoundaryNode[key >> 32] = this->BoundaryNode[key & 0xffffffffu] = 1;
      }
    }
  }

  /// The element across side a-b from e, -1 on the boundary (or where there is no such side).
  int Neighbour(int e, int a, int b) const
  {
    const auto it = this->Edges.find(EdgeKey(a, b));
    if (it == this->Edges.end())
    {
      return -1;
    }
    return it->second[0] == e ? it->second[1] : it->second[0];
  }
  bool HasEdge(int a, int b) const { return this->Edges.count(EdgeKey(a, b)) > 0; }
  bool OnBoundary(int a, int b) const
  {
    const auto it = this->Edges.find(EdgeKey(a, b));
    return it != this->Edges.end() && it->second[1] < 0;
  }
  bool Irregular(int v, int degree) const { return !this->BoundaryNode[v] && degree != 4; }

  /// Irregular interior vertices of the final mesh removed by replacing the elements `region`
  /// (each leftover triangle a valence-3 centre) by quads whose sides inside the region are
  /// `added`; the sides inside the region now go.
  int Gain(const std::vector<int>& region, const std::vector<std::pair<int, int>>& added) const
  {
    std::map<int, int> change;
    int gain = 0;
    for (int e : region)
    {
      const auto& v = this->Nodes[e];
      gain += v.size() == 3;
      for (size_t k = 0; k < v.size(); ++k)
      {
        const int a = v[k], b = v[(k + 1) % v.size()];
        const int other = this->Neighbour(e, a, b);
        if (a < b && std::find(region.begin(), region.end(), other) != region.end())
        {
          --change[a];
          --change[b];
        }
      }
    }
    for (const auto& [a, b] : added)
    {
      ++change[a];
      ++change[b];
    }
    for (const auto& [v, d] : change)
    {
      gain += this->Irregular(v, this->Degree[v]) - this->Irregular(v, this->Degree[v] + d);
    }
    return gain;
  }

  void Replace(const std::vector<int>& region, const std::vector<std::array<int, 4>>& quads)
  {
    for (int e : region)
    {
      const auto& v = this->Nodes[e];
      for (size_t k = 0; k < v.size(); ++k)
      {
        const int a = v[k], b = v[(k + 1) % v.size()];
        auto it = this->Edges.find(EdgeKey(a, b));
        auto& pair = it->second;
        if (pair[0] == e)
        {
          pair[0] = pair[1];
        }
        pair[1] = -1;
        if (pair[0] < 0)
        {
          this->Edges.erase(it);
          --this->Degree[a];
          --this->Degree[b];
        }
      }
      this->Alive[e] = 0;
    }
    for (const auto& q : quads)
    {
      this->Add({ q[0], q[1], q[2], q[3] });
    }
  }

  MixedMesh ToMixed(const std::vector<Vec2>& points) const
  {
    MixedMesh out;
    out.Points = points;
    for (size_t e = 0; e < this->Nodes.size(); ++e)
    {
      const auto& v = this->Nodes[e];
      if (this->Alive[e] && v.size() == 4)
      {
        out.Quads.push_back({ { v[0], v[1], v[2], v[3] } });
      }
      else if (this->Alive[e])
      {
        out.Triangles.push_back({ { v[0], v[1], v[2] } });
      }
    }
    return out;
  }

  std::vector<std::vector<int>> Nodes; ///< counter-clockwise, of every element ever made
  std::vector<char> Alive;
  std::vector<int> Degree;

private:
  void Add(std::vector<int> v)
  {
    const int e = static_cast<int>(this->Nodes.size());
    for (size_t k = 0; k < v.size(); ++k)
    {
      const int a = v[k], b = v[(k + 1) % v.size()];
      auto [it, added] = this->Edges.try_emplace(EdgeKey(a, b), std::array<int, 2>{ { e, -1 } });
      if (added)
      {
        ++this->Degree[a];
        ++this->Degree[b];
      }
      else
      {
        (it->second[0] < 0 ? it->second[0] : it->second[1]) = e;
      }
    }
    this->Nodes.push_back(std::move(v));
    this->Alive.push_back(1);
  }

  std::unordered_map<uint64_t, std::array<int, 2>> Edges; ///< the one or two elements at an edge
  std::vector<char> BoundaryNode;
};

/// The counter-clockwise boundary of a region of elements, or an empty list where it is not one
/// loop of distinct nodes through all of the region's nodes.
std::vector<int> RegionBoundary(const ElementMesh& m, const std::vector<int>& region)
{
  std::map<int, int> next;
  for (int e : region)
  {
    const auto& v = m.Nodes[e];
    for (size_t k = 0; k < v.size(); ++k)
    {
      const int a = v[k], b = v[(k + 1) % v.size()];
      if (std::find(region.begin(), region.end(), m.Neighbour(e, a, b)) == region.end() &&
        !next.emplace(a, b).second)
      {
        return {};
      }
    }
  }
  std::vector<int> loop{ next.begin()->first };
  while (loop.size() <= next.size())
  {
    const auto it = next.find(loop.back());
    if (it == next.end())
    {
      return {};
    }
    if (it->second == loop.front())
    {
      break;
    }
    loop.push_back(it->second);
  }
  // Every node of the region on its boundary (none would be left out of the mesh).
  std::set<int> nodes;
  for (int e : region)
  {
    nodes.insert(m.Nodes[e].begin(), m.Nodes[e].end());
  }
  return loop.size() == next.size() && nodes.size() == loop.size() ? loop : std::vector<int>{};
}

/// Every way to cut the polygon `loop` (counter-clockwise, an even number of nodes) into quads
/// whose corners are its nodes: the quad on the side loop[0]-loop[1], then the polygons it leaves.
std::vector<std::vector<std::array<int, 4>>> Quadrangulations(const std::vector<int>& loop)
{
  const int n = static_cast<int>(loop.size());
  if (n < 4 || n % 2)
  {
    return n == 2 ? std::vector<std::vector<std::array<int, 4>>>{ {} }
                  : std::vector<std::vector<std::array<int, 4>>>{};
  }
  auto part = [&](int from, int to) // loop[from..to], and loop[0] when to == n
  {
    std::vector<int> v;
    for (int k = from; k <= to; ++k)
    {
      v.push_back(loop[k % n]);
    }
    return v;
  };
  std::vector<std::vector<std::array<int, 4>>> all;
  for (int a = 2; a < n; a += 2)
  {
    for (int b = a + 1; b < n; b += 2)
    {
      const auto left = Quadrangulations(part(1, a)), middle = Quadrangulations(part(a, b)),
                 right = Quadrangulations(part(b, n));
      for (const auto& l : left)
      {
        for (const auto& c : middle)
        {
          for (const auto& r : right)
          {
            std::vector<std::array<int, 4>> quads{ { { loop[0], loop[1], loop[a], loop[b] } } };
            quads.insert(quads.end(), l.begin(), l.end());
            quads.insert(quads.end(), c.begin(), c.end());
            quads.insert(quads.end(), r.begin(), r.end());
            all.push_back(quads);
          }
        }
      }
    }
  }
  return all;
}

struct Recut
{
  int Gain;
  double Score; ///< the lowest MetricShape of its quads
  std::vector<int> Region;
  std::vector<std::array<int, 4>> Quads;
  std::vector<std::pair<int, int>> Added; ///< the quads' sides inside the region
};
}

int RecutLeftoverTriangles(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric, int maxQuads,
  int passes, int minimumGain)
{
  if (mesh.Triangles.size() < 2)
  {
    return 0;
  }
  ElementMesh m(mesh);
  // The cuts of a polygon of n nodes, as indices along it, built once for each n met.
  std::vector<std::vector<std::vector<std::array<int, 4>>>> cuts;
  auto evaluate = [&](const std::vector<int>& region, Recut& best)
  {
    const std::vector<int> loop = RegionBoundary(m, region);
    const size_t size = loop.size();
    if (cuts.size() <= size)
    {
      cuts.resize(size + 1);
    }
    if (cuts[size].empty())
    {
      std::vector<int> along(size);
      std::iota(along.begin(), along.end(), 0);
      cuts[size] = Quadrangulations(along);
    }
    bool any = false;
    for (const auto& cut : cuts[size])
    {
      std::vector<std::array<int, 4>> quads(cut.size());
      for (size_t i = 0; i < cut.size(); ++i)
      {
        for (int k = 0; k < 4; ++k)
        {
          quads[i][k] = loop[cut[i][k]];
        }
      }
      std::vector<std::pair<int, int>> added;
      double sine = 1.0, score = 1.0;
      bool fits = true;
      for (const auto& q : quads)
      {
        std::array<Vec2, 4> x;
        for (int k = 0; k < 4; ++k)
        {
          x[k] = mesh.Points[q[k]];
        }
        for (int k = 0; k < 4 && fits; ++k)
        {
          fits = Orient2D(x[(k + 3) % 4], x[k], x[(k + 1) % 4]) > 0;
        }
        if (!fits)
        {
          break;
        }
        double corner;
        score = std::min(score, MetricShape(x, metric, corner));
        sine = std::min(sine, corner);
        // As in the merge, a corner between two boundary edges must be far from flat.
        bool side[4];
        for (int k = 0; k < 4; ++k)
        {
          side[k] = m.OnBoundary(q[k], q[(k + 1) % 4]);
        }
        fits = BoundaryCornersFit(x, side, metric);
        for (int k = 0; k < 4 && fits; ++k)
        {
          const int v = q[k], n = q[(k + 1) % 4];
          // A side inside the region is new: not an edge of the mesh yet.
          const auto along = std::find(loop.begin(), loop.end(), v);
          if (loop[(along - loop.begin() + 1) % loop.size()] != n)
          {
            fits = fits && !m.HasEdge(v, n);
            if (v < n)
            {
              added.emplace_back(v, n);
            }
          }
        }
      }
      if (!fits || sine < MinimumMergeSine)
      {
        continue;
      }
      const int gain = m.Gain(region, added);
      if (gain >= minimumGain &&
        (!any || gain > best.Gain || (gain == best.Gain && score > best.Score)))
      {
        best = { gain, score, region, quads, added };
        any = true;
      }
    }
    return any;
  };

  int recuts = 0;
  for (int pass = 0; pass < passes; ++pass)
  {
    std::vector<Recut> found;
    const int ne = static_cast<int>(m.Nodes.size());
    for (int t1 = 0; t1 < ne; ++t1)
    {
      if (!m.Alive[t1] || m.Nodes[t1].size() != 3)
      {
        continue;
      }
      const auto tv = m.Nodes[t1];
      for (int j = 0; j < 3; ++j)
      {
        const int u = m.Neighbour(t1, tv[j], tv[(j + 1) % 3]);
        if (u < 0)
        {
          continue;
        }
        // Paths from t1 through up to maxQuads quads to another leftover triangle.
        std::vector<int> path{ t1, u };
        std::function<void()> grow = [&]()
        {
          const int e = path.back();
          Recut best;
          if (m.Nodes[e].size() == 3)
          {
            if (e > t1 && evaluate(path, best))
            {
              found.push_back(best);
            }
            return;
          }
          if (static_cast<int>(path.size()) - 1 > maxQuads)
          {
            return;
          }
          const auto& v = m.Nodes[e]; // no element is added while searching
          for (int i = 0; i < 4; ++i)
          {
            const int next = m.Neighbour(e, v[i], v[(i + 1) % 4]);
            if (next >= 0 && std::find(path.begin(), path.end(), next) == path.end())
            {
              path.push_back(next);
              grow();
              path.pop_back();
            }
          }
        };
        grow();
      }
    }
    std::sort(found.begin(), found.end(),
      [](const Recut& x, const Recut& y)
      {
        if (x.Gain != y.Gain)
        {
          return x.Gain > y.Gain;
        }
        if (x.Score != y.Score)
        {
          return x.Score > y.Score;
        }
        return x.Region < y.Region;
      });
    int made = 0;
    for (const Recut& r : found)
    {
      // Earlier recuts of this pass may have taken an element or an edge, or changed degrees.
      bool free = std::all_of(r.Region.begin(), r.Region.end(), [&](int e) { return m.Alive[e]; });
      for (const auto& [a, b] : r.Added)
      {
        free = free && !m.HasEdge(a, b);
      }
      if (free && m.Gain(r.Region, r.Added) >= minimumGain)
      {
        m.Replace(r.Region, r.Quads);
        ++made;
      }
    }
    recuts += made;
    if (made == 0)
    {
      break;
    }
  }
  if (recuts > 0)
  {
    mesh = m.ToMixed(mesh.Points);
  }
  return recuts;
}

namespace
{
/// The centre of an element split into quads: the mean of its edge midpoints mx (each mx[j] on the
/// side from x[j] to x[j+1]), unless a boundary midpoint moved onto a curved input boundary leaves
/// a sub-quad non-convex there; then the centroid of the region of centres that make every sub-quad
/// strictly convex (half-planes clipped from the element's bounding box), when it is not empty.
Vec2 SplitCentre(const Vec2* x, const Vec2* mx, int n)
{
  Vec2 c{ 0.0, 0.0 };
  for (int j = 0; j < n; ++j)
  {
    c = c + (1.0 / n) * mx[j];
  }
  // Sub-quad j is (x[j], mx[j], c, mx[j-1]), counter-clockwise. Its corners at mx[j], c and
  // mx[j-1] are strictly convex when c is strictly left of the directed lines (x[j], mx[j]),
  // (mx[j-1], mx[j]) and (mx[j-1], x[j]) (the corner at x[j] does not depend on c).
  std::vector<std::pair<Vec2, Vec2>> lines;
  for (int j = 0; j < n; ++j)
  {
    const Vec2 prev = mx[(j + n - 1) % n];
    lines.emplace_back(x[j], mx[j]);
    lines.emplace_back(prev, mx[j]);
    lines.emplace_back(prev, x[j]);
  }
  auto inside = [&](Vec2 p)
  {
    for (const auto& l : lines)
    {
      if (Orient2D(l.first, l.second, p) <= 0.0)
      {
        return false;
      }
    }
    return true;
  };
  if (inside(c))
  {
    return c;
  }
  Vec2 lo = x[0], hi = x[0];
  for (int j = 0; j < n; ++j)
  {
    for (Vec2 p : { x[j], mx[j] })
    {
      lo = { std::min(lo.x, p.x), std::min(lo.y, p.y) };
      hi = { std::max(hi.x, p.x), std::max(hi.y, p.y) };
    }
  }
  std::vector<Vec2> region{ lo, { hi.x, lo.y }, hi, { lo.x, hi.y } };
  for (size_t k = 0; k < lines.size() && !region.empty(); ++k)
  {
    // Keep the side where f(p) = Cross(b - a, p - a), Orient2D's sign, is positive.
    const Vec2 a = lines[k].first, b = lines[k].second;
    auto f = [&](Vec2 p) { return Cross(b - a, p - a); };
    std::vector<Vec2> clipped;
    for (size_t i = 0; i < region.size(); ++i)
    {
      const Vec2 p = region[i], q = region[(i + 1) % region.size()];
      const double fp = f(p), fq = f(q);
      if (fp > 0.0)
      {
        clipped.push_back(p);
      }
      if ((fp > 0.0) != (fq > 0.0))
      {
        clipped.push_back(p + (fp / (fp - fq)) * (q - p));
      }
    }
    region.swap(clipped);
  }
  if (region.size() < 3)
  {
    return c;
  }
  // The area centroid of the convex region.
  double area = 0.0;
  Vec2 g{ 0.0, 0.0 };
  for (size_t i = 0; i < region.size(); ++i)
  {
    const Vec2 p = region[i], q = region[(i + 1) % region.size()];
    const double w = Cross(p, q);
    area += w;
    g = g + (w / 3.0) * (p + q);
  }
  if (!(std::fabs(area) > 0.0))
  {
    return c;
  }
  const Vec2 centre = (1.0 / area) * g;
  return inside(centre) ? centre : c;
}
}

MixedMesh SplitToQuads(
  const MixedMesh& mesh, const std::map<std::pair<int, int>, Vec2>& boundaryMidpoints)
{
  MixedMesh out;
  out.Points = mesh.Points;
  std::map<std::pair<int, int>, int> midpoint;
  auto mid = [&](int a, int b)
  {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = midpoint.find(key);
    if (it != midpoint.end())
    {
      return it->second;
    }
    auto bm = boundaryMidpoints.find(key);
    const Vec2 p =
      bm != boundaryMidpoints.end() ? bm->second : 0.5 * (mesh.Points[a] + mesh.Points[b]);
    out.Points.push_back(p);
    const int id = static_cast<int>(out.Points.size()) - 1;
    midpoint.emplace(key, id);
    return id;
  };
  // One element of n corners: n quads (corner j, midpoint j, centre, midpoint j - 1).
  auto split = [&](const int* v, int n)
  {
    int m[4];
    Vec2 x[4], mx[4];
    for (int j = 0; j < n; ++j)
    {
      m[j] = mid(v[j], v[(j + 1) % n]);
      x[j] = out.Points[v[j]];
      mx[j] = out.Points[m[j]];
    }
    out.Points.push_back(SplitCentre(x, mx, n));
    const int ci = static_cast<int>(out.Points.size()) - 1;
    for (int j = 0; j < n; ++j)
    {
      out.Quads.push_back({ { v[j], m[j], ci, m[(j + n - 1) % n] } });
    }
  };
  for (const auto& q : mesh.Quads)
  {
    split(q.data(), 4);
  }
  for (const auto& t : mesh.Triangles)
  {
    split(t.data(), 3);
  }
  return out;
}
}
