#include "aqmTriangulation.h"

#include "aqmError.h"
#include "aqmPredicates.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <sstream>

namespace aqm
{
namespace
{
/// Flip budgets (times the number of edges): they bound the work whatever the input; a correct
/// input needs far fewer flips (a handful per edge).
constexpr int RecoveryBudget = 64;
constexpr int MetricFlipBudget = 16;

uint64_t Morton(uint32_t x, uint32_t y)
{
  auto spread = [](uint64_t v)
  {
    v &= 0xffffffffu;
    v = (v | (v << 16)) & 0x0000ffff0000ffffull;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffull;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0full;
    v = (v | (v << 2)) & 0x3333333333333333ull;
    v = (v | (v << 1)) & 0x5555555555555555ull;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

std::string Segment(int a, int b)
{
  return "the boundary segment between nodes " + std::to_string(a) + " and " + std::to_string(b);
}
}

int Triangulation::NewTri(int a, int b, int c)
{
  Tri t;
  t.V = { { a, b, c } };
  this->T.push_back(t);
  const int id = static_cast<int>(this->T.size()) - 1;
  this->VertexTri[a] = this->VertexTri[b] = this->VertexTri[c] = id;
  return id;
}

int Triangulation::EdgeIndex(int t, int a, int b) const
{
  const auto& v = this->T[t].V;
  for (int k = 0; k < 3; ++k)
  {
    const int p = v[(k + 1) % 3], q = v[(k + 2) % 3];
    if ((p == a && q == b) || (p == b && q == a))
    {
      return k;
    }
  }
  return -1;
}

int Triangulation::BackIndex(int n, int a, int b) const
{
  return n >= 0 ? this->EdgeIndex(n, a, b) : -1;
}

void Triangulation::Link(int t, int k, int u, int l)
{
  this->T[t].N[k] = u;
  if (u >= 0)
  {
    this->T[u].N[l] = t;
  }
}

int Triangulation::Locate(Vec2 p, int t) const
{
  // Visibility walk; the starting edge rotates so that the walk cannot cycle.
  const size_t limit = 4 * this->T.size() + 16;
  for (size_t step = 0; step < limit; ++step)
  {
    const Tri& tri = this->T[t];
    int next = -1;
    for (int j = 0; j < 3; ++j)
    {
      const int k = static_cast<int>((j + step) % 3);
      if (Orient2D(this->P[tri.V[(k + 1) % 3]], this->P[tri.V[(k + 2) % 3]], p) < 0)
      {
        next = tri.N[k];
        break;
      }
    }
    if (next < 0)
    {
      return t;
    }
    t = next;
  }
  throw InputError("the point location did not terminate (degenerate node positions)");
}

bool Triangulation::Flip(int t, int k)
{
  const int u = this->T[t].N[k];
  const int a = this->T[t].V[k], b = this->T[t].V[(k + 1) % 3], c = this->T[t].V[(k + 2) % 3];
  const int l = this->EdgeIndex(u, b, c);
  const int d = this->T[u].V[l];
  // Outer neighbours and constraint flags before the flip.
  const int kab = this->EdgeIndex(t, a, b), kca = this->EdgeIndex(t, c, a);
  const int lbd = this->EdgeIndex(u, b, d), ldc = this->EdgeIndex(u, d, c);
  const int nab = this->T[t].N[kab], nca = this->T[t].N[kca];
  const int nbd = this->T[u].N[lbd], ndc = this->T[u].N[ldc];
  const bool cab = this->T[t].C[kab], cca = this->T[t].C[kca];
  const bool cbd = this->T[u].C[lbd], cdc = this->T[u].C[ldc];
  const int bab = this->BackIndex(nab, a, b), bca = this->BackIndex(nca, c, a),
            bbd = this->BackIndex(nbd, b, d), bdc = this->BackIndex(ndc, d, c);
  // t = (a, b, d), u = (a, d, c).
  this->T[t].V = { { a, b, d } };
  this->T[u].V = { { a, d, c } };
  this->T[t].C = { { cbd, false, cab } };
  this->T[u].C = { { cdc, cca, false } };
  this->Link(t, 0, nbd, bbd);
  this->Link(t, 1, u, 2);
  this->Link(t, 2, nab, bab);
  this->Link(u, 0, ndc, bdc);
  this->Link(u, 1, nca, bca);
  this->VertexTri[a] = this->VertexTri[b] = this->VertexTri[d] = t;
  this->VertexTri[c] = u;
  ++this->Flips;
  return true;
}

void Triangulation::Legalize(std::vector<std::pair<int, int>>& stack, int v)
{
  while (!stack.empty())
  {
    const auto [t, k] = stack.back();
    stack.pop_back();
    const int u = this->T[t].N[k];
    if (u < 0 || this->T[t].C[k] || this->T[t].V[k] != v)
    {
      continue;
    }
    const auto& tv = this->T[t].V;
    const int l = this->EdgeIndex(u, tv[(k + 1) % 3], tv[(k + 2) % 3]);
    const int d = this->T[u].V[l];
    if (InCircle(this->P[tv[0]], this->P[tv[1]], this->P[tv[2]], this->P[d]) > 0)
    {
      this->Flip(t, k);
      // Both triangles now hold v at index 0: check the edges opposite it.
      stack.emplace_back(t, 0);
      stack.emplace_back(u, 0);
    }
  }
}

void Triangulation::Insert(int v, int& hint)
{
  const Vec2 p = this->P[v];
  const int t = this->Locate(p, hint);
  const auto tv = this->T[t].V;
  int zeros = 0, onEdge = -1;
  for (int k = 0; k < 3; ++k)
  {
    if (Orient2D(this->P[tv[(k + 1) % 3]], this->P[tv[(k + 2) % 3]], p) == 0)
    {
      ++zeros;
      onEdge = k;
    }
  }
  if (zeros >= 2)
  {
    int other = tv[0];
    for (int k = 0; k < 3; ++k)
    {
      if (this->P[tv[k]].x == p.x && this->P[tv[k]].y == p.y)
      {
        other = tv[k];
      }
    }
    throw InputError("nodes " + std::to_string(other) + " and " + std::to_string(v) + " coincide");
  }
  std::vector<std::pair<int, int>> stack;
  if (onEdge < 0)
  {
    const int a = tv[0], b = tv[1], c = tv[2];
    const auto n = this->T[t].N;
    const auto cf = this->T[t].C;
    const int ba = this->BackIndex(n[0], b, c), bb = this->BackIndex(n[1], c, a),
              bc = this->BackIndex(n[2], a, b);
    // t becomes (v, b, c); new (a, v, c) and (a, b, v).
    this->T[t].V = { { v, b, c } };
    this->T[t].C = { { cf[0], false, false } };
    const int tb = this->NewTri(a, v, c);
    const int tc = this->NewTri(a, b, v);
    this->VertexTri[b] = this->VertexTri[c] = t;
    this->T[tb].C = { { false, cf[1], false } };
    this->T[tc].C = { { false, false, cf[2] } };
    this->Link(t, 0, n[0], ba);
    this->Link(t, 1, tb, 0);
    this->Link(t, 2, tc, 0);
    this->Link(tb, 1, n[1], bb);
    this->Link(tb, 2, tc, 1);
    this->Link(tc, 2, n[2], bc);
    stack = { { t, 0 }, { tb, 1 }, { tc, 2 } };
    hint = t;
  }
  else
  {
    // Split the edge opposite tv[onEdge] and the triangle across it.
    const int c = tv[onEdge], a = tv[(onEdge + 1) % 3], b = tv[(onEdge + 2) % 3];
    const int u = this->T[t].N[onEdge];
    if (u < 0)
    {
      throw InputError("node " + std::to_string(v) + " lies on the hull of the triangulation");
    }
    const int l = this->EdgeIndex(u, a, b);
    const int d = this->T[u].V[l];
    const bool cab = this->T[t].C[onEdge];
    const int kbc = this->EdgeIndex(t, b, c), kca = this->EdgeIndex(t, c, a);
    const int lad = this->EdgeIndex(u, a, d), ldb = this->EdgeIndex(u, d, b);
    const int nbc = this->T[t].N[kbc], nca = this->T[t].N[kca];
    const int nad = this->T[u].N[lad], ndb = this->T[u].N[ldb];
    const bool cbc = this->T[t].C[kbc], cca = this->T[t].C[kca];
    const bool cad = this->T[u].C[lad], cdb = this->T[u].C[ldb];
    const int bbc = this->BackIndex(nbc, b, c), bca = this->BackIndex(nca, c, a),
              bad = this->BackIndex(nad, a, d), bdb = this->BackIndex(ndb, d, b);
    // t1 = (c, a, v), t2 = (c, v, b), u1 = (d, b, v), u2 = (d, v, a).
    const int t1 = t, u1 = u;
    this->T[t1].V = { { c, a, v } };
    this->T[u1].V = { { d, b, v } };
    const int t2 = this->NewTri(c, v, b);
    const int u2 = this->NewTri(d, v, a);
    this->VertexTri[a] = t1;
    this->VertexTri[b] = u1;
    this->T[t1].C = { { cab, false, cca } };
    this->T[t2].C = { { cab, cbc, false } };
    this->T[u1].C = { { cab, false, cdb } };
    this->T[u2].C = { { cab, cad, false } };
    this->Link(t1, 0, u2, 0);
    this->Link(t1, 1, t2, 2);
    this->Link(t1, 2, nca, bca);
    this->Link(t2, 0, u1, 0);
    this->Link(t2, 1, nbc, bbc);
    this->Link(u1, 1, u2, 2);
    this->Link(u1, 2, ndb, bdb);
    this->Link(u2, 1, nad, bad);
    stack = { { t1, 2 }, { t2, 1 }, { u1, 2 }, { u2, 1 } };
    // Legalize expects v at the index of the edge: rotate so that v is V[k] for each pushed edge.
    hint = t1;
  }
  // Rotate every new triangle so that v is V[0] (Legalize checks the edge opposite v).
  for (auto& e : stack)
  {
    auto& tri = this->T[e.first];
    while (tri.V[0] != v)
    {
      std::rotate(tri.V.begin(), tri.V.begin() + 1, tri.V.end());
      std::rotate(tri.N.begin(), tri.N.begin() + 1, tri.N.end());
      std::rotate(tri.C.begin(), tri.C.begin() + 1, tri.C.end());
    }
    e.second = 0;
  }
  this->Legalize(stack, v);
}

bool Triangulation::FindEdge(int a, int b, int& t, int& k) const
{
  const int start = this->VertexTri[a];
  for (int dir = 0; dir < 2; ++dir)
  {
    int cur = start;
    for (size_t guard = 0; guard < this->T.size() + 1 && cur >= 0; ++guard)
    {
      const auto& tri = this->T[cur];
      const int i = tri.V[0] == a ? 0 : (tri.V[1] == a ? 1 : 2);
      for (int j = 1; j <= 2; ++j)
      {
        if (tri.V[(i + j) % 3] == b)
        {
          t = cur;
          k = 3 - i - (i + j) % 3; // the edge a-b is opposite the third vertex
          return true;
        }
      }
      // Rotate around a: counter-clockwise across the edge (a, V[i+1]), clockwise across (a,
      // V[i+2]).
      cur = dir == 0 ? tri.N[(i + 2) % 3] : tri.N[(i + 1) % 3];
      if (cur == start)
      {
        return false;
      }
    }
  }
  return false;
}

void Triangulation::RecoverSegment(int a, int b)
{
  int t = -1, k = -1;
  if (this->FindEdge(a, b, t, k))
  {
    const int u = this->T[t].N[k];
    this->T[t].C[k] = true;
    if (u >= 0)
    {
      this->T[u].C[this->EdgeIndex(u, a, b)] = true;
    }
    return;
  }
  const Vec2 pa = this->P[a], pb = this->P[b];
  // The edges crossed by the open segment a-b, by walking from a.
  std::deque<std::pair<int, int>> crossing;
  {
    int cur = this->VertexTri[a], p = -1, q = -1;
    bool found = false;
    for (size_t guard = 0; guard < this->T.size() + 1 && !found; ++guard)
    {
      const auto& tri = this->T[cur];
      const int i = tri.V[0] == a ? 0 : (tri.V[1] == a ? 1 : 2);
      const int v1 = tri.V[(i + 1) % 3], v2 = tri.V[(i + 2) % 3];
      const int o1 = Orient2D(pa, pb, this->P[v1]), o2 = Orient2D(pa, pb, this->P[v2]);
      for (int v : { v1, v2 })
      {
        const int o = v == v1 ? o1 : o2;
        if (o == 0 && Dot(this->P[v] - pa, pb - pa) > 0.0)
        {
          throw InputError(Segment(a, b) + " passes through node " + std::to_string(v));
        }
      }
      if (o1 < 0 && o2 > 0)
      {
        p = v1;
        q = v2;
        t = cur;
        found = true;
        break;
      }
      cur = tri.N[(i + 2) % 3];
      if (cur < 0)
      {
        break;
      }
    }
    if (!found)
    {
      throw InputError(Segment(a, b) + " cannot be recovered (no triangle at node " +
        std::to_string(a) + " faces it)");
    }
    while (true)
    {
      crossing.emplace_back(p, q);
      const int kk = this->EdgeIndex(t, p, q);
      const int u = this->T[t].N[kk];
      if (u < 0)
      {
        throw InputError(Segment(a, b) + " leaves the triangulation");
      }
      const int r = this->T[u].V[this->EdgeIndex(u, p, q)];
      if (r == b)
      {
        break;
      }
      const int o = Orient2D(pa, pb, this->P[r]);
      if (o == 0)
      {
        throw InputError(Segment(a, b) + " passes through node " + std::to_string(r));
      }
      if (o < 0)
      {
        p = r;
      }
      else
      {
        q = r;
      }
      t = u;
    }
  }
  // Flip the crossing edges away (Sloan).
  const size_t budget = RecoveryBudget * (crossing.size() + 4);
  for (size_t iter = 0; !crossing.empty(); ++iter)
  {
    if (iter > budget)
    {
      throw InputError(Segment(a, b) + " cannot be recovered by edge flips");
    }
    const auto [p, q] = crossing.front();
    crossing.pop_front();
    int tt = -1, kk = -1;
    if (!this->FindEdge(p, q, tt, kk))
    {
      continue;
    }
    const int u = this->T[tt].N[kk];
    const int c = this->T[tt].V[kk];
    const int d = this->T[u].V[this->EdgeIndex(u, p, q)];
    // Convex quad (c, p, d, q) in some orientation: the diagonal c-d separates p and q strictly.
    const bool convex =
      Orient2D(this->P[c], this->P[d], this->P[p]) * Orient2D(this->P[c], this->P[d], this->P[q]) <
      0;
    if (!convex)
    {
      crossing.emplace_back(p, q);
      continue;
    }
    this->Flip(tt, kk);
    if ((c == a && d == b) || (c == b && d == a))
    {
      continue;
    }
    const int oc = Orient2D(pa, pb, this->P[c]), od = Orient2D(pa, pb, this->P[d]);
    const bool shared = c == a || c == b || d == a || d == b;
    if (!shared && oc * od < 0)
    {
      crossing.emplace_back(c, d);
    }
  }
  if (!this->FindEdge(a, b, t, k))
  {
    throw InputError(Segment(a, b) + " cannot be recovered");
  }
  const int u = this->T[t].N[k];
  this->T[t].C[k] = true;
  if (u >= 0)
  {
    this->T[u].C[this->EdgeIndex(u, a, b)] = true;
  }
}

void Triangulation::ClassifyInside()
{
  // Even-odd flood fill from a triangle of the super triangle, across the edges.
  std::vector<int> depth(this->T.size(), -1);
  std::deque<int> queue;
  for (size_t t = 0; t < this->T.size(); ++t)
  {
    for (int v : this->T[t].V)
    {
      if (v >= this->NumInput && depth[t] < 0)
      {
        depth[t] = 0;
        queue.push_back(static_cast<int>(t));
      }
    }
  }
  while (!queue.empty())
  {
    const int t = queue.front();
    queue.pop_front();
    for (int k = 0; k < 3; ++k)
    {
      const int u = this->T[t].N[k];
      if (u >= 0 && depth[u] < 0)
      {
        depth[u] = depth[t] + (this->T[t].C[k] ? 1 : 0);
        // A triangle reached first through a constraint may also be reachable without one: breadth
        // first order visits the lower depths first only per layer, so propagate minimum depths.
        queue.push_back(u);
      }
      else if (u >= 0 && depth[u] > depth[t] + (this->T[t].C[k] ? 1 : 0))
      {
        depth[u] = depth[t] + (this->T[t].C[k] ? 1 : 0);
        queue.push_back(u);
      }
    }
  }
  for (size_t t = 0; t < this->T.size(); ++t)
  {
    bool super = false;
    for (int v : this->T[t].V)
    {
      super = super || v >= this->NumInput;
    }
    this->T[t].Inside = !super && depth[t] % 2 == 1;
  }
}

Triangulation::Triangulation(
  const std::vector<Vec2>& points, const std::vector<std::array<int, 2>>& segments)
  : P(points)
  , NumInput(static_cast<int>(points.size()))
{
  if (points.size() < 3)
  {
    throw InputError("fewer than 3 nodes to triangulate");
  }
  Vec2 lo = points[0], hi = points[0];
  for (const Vec2& p : points)
  {
    lo = { std::min(lo.x, p.x), std::min(lo.y, p.y) };
    hi = { std::max(hi.x, p.x), std::max(hi.y, p.y) };
  }
  const Vec2 c = 0.5 * (lo + hi);
  const double r = std::max(hi.x - lo.x, hi.y - lo.y) + 1e-300;
  // A super triangle far enough that it does not disturb the hull's Delaunay property much; its
  // triangles are removed anyway, and the boundary segments are recovered by flips.
  this->P.push_back({ c.x - 64 * r, c.y - 64 * r });
  this->P.push_back({ c.x + 64 * r, c.y - 64 * r });
  this->P.push_back({ c.x, c.y + 64 * r });
  this->VertexTri.assign(this->P.size(), -1);
  this->NewTri(this->NumInput, this->NumInput + 1, this->NumInput + 2);

  // Insert along a Z-order curve, so that each walk is short.
  std::vector<std::pair<uint64_t, int>> order;
  order.reserve(points.size());
  for (int i = 0; i < this->NumInput; ++i)
  {
    const double fx = (points[i].x - lo.x) / r, fy = (points[i].y - lo.y) / r;
    order.emplace_back(
      Morton(static_cast<uint32_t>(fx * 4294967295.0), static_cast<uint32_t>(fy * 4294967295.0)),
      i);
  }
  std::sort(order.begin(), order.end());
  int hint = 0;
  for (const auto& o : order)
  {
    this->Insert(o.second, hint);
  }
  for (const auto& s : segments)
  {
    this->RecoverSegment(s[0], s[1]);
  }
  // Flips made by the recovery may have broken the empty-circle property: restore it (constrained).
  {
    std::vector<std::pair<int, int>> stack;
    for (size_t t = 0; t < this->T.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        stack.emplace_back(static_cast<int>(t), k);
      }
    }
    const size_t budget = 16 * stack.size() + 64;
    for (size_t iter = 0; !stack.empty() && iter < budget; ++iter)
    {
      const auto [t, k] = stack.back();
      stack.pop_back();
      const int u = this->T[t].N[k];
      if (u < 0 || this->T[t].C[k])
      {
        continue;
      }
      const auto& tv = this->T[t].V;
      const int d = this->T[u].V[this->EdgeIndex(u, tv[(k + 1) % 3], tv[(k + 2) % 3])];
      if (InCircle(this->P[tv[0]], this->P[tv[1]], this->P[tv[2]], this->P[d]) > 0)
      {
        this->Flip(t, k);
        for (int j = 0; j < 3; ++j)
        {
          stack.emplace_back(t, j);
          stack.emplace_back(u, j);
        }
      }
    }
  }
  this->ClassifyInside();
}

int Triangulation::FlipToMetricDelaunay(const std::function<Metric(Vec2)>& metric)
{
  const int before = this->Flips;
  std::vector<std::pair<int, int>> stack;
  for (size_t t = 0; t < this->T.size(); ++t)
  {
    if (this->T[t].Inside)
    {
      for (int k = 0; k < 3; ++k)
      {
        stack.emplace_back(static_cast<int>(t), k);
      }
    }
  }
  const size_t budget = MetricFlipBudget * stack.size() + 64;
  size_t flips = 0;
  while (!stack.empty() && flips < budget)
  {
    const auto [t, k] = stack.back();
    stack.pop_back();
    const int u = this->T[t].N[k];
    if (u < 0 || this->T[t].C[k] || !this->T[u].Inside)
    {
      continue;
    }
    const auto tv = this->T[t].V;
    const int a = tv[k], b = tv[(k + 1) % 3], c = tv[(k + 2) % 3];
    const int d = this->T[u].V[this->EdgeIndex(u, b, c)];
    const Vec2 pa = this->P[a], pb = this->P[b], pc = this->P[c], pd = this->P[d];
    // The flip must keep both triangles counter-clockwise: quad a, b, d, c strictly convex.
    if (Orient2D(pa, pb, pd) <= 0 || Orient2D(pa, pd, pc) <= 0)
    {
      continue;
    }
    // The barycentre summed in the nodes' index order, so that both diagonals of a quad are
    // tested on the very same points in the metric's unit space, whose exact incircle signs then
    // agree. Summed in the order of the diagonal tested, its rounding (and the metric there)
    // differed between the two, and where the four nodes are cocircular in the metric, as in a
    // layer's lattice, one edge was flipped back and forth until the budget ran out (1.1 million
    // times in the ramp's triangulation at sizes x0.25, 17 s; 410,000 in the boundary layer's).
    std::array<int, 4> q{ a, b, c, d };
    std::sort(q.begin(), q.end());
    const Vec2 bary = 0.25 * (((this->P[q[0]] + this->P[q[1]]) + this->P[q[2]]) + this->P[q[3]]);
    const Frame f = Decompose(metric(bary));
    const Vec2 ta = f.ToUnit(pa - bary), tb = f.ToUnit(pb - bary), tc = f.ToUnit(pc - bary),
               td = f.ToUnit(pd - bary);
    if (Orient2D(ta, tb, tc) <= 0 || InCircle(ta, tb, tc, td) <= 0)
    {
      continue;
    }
    this->Flip(t, k);
    ++flips;
    for (int j = 0; j < 3; ++j)
    {
      stack.emplace_back(t, j);
      stack.emplace_back(u, j);
    }
  }
  return this->Flips - before;
}

std::vector<Triangulation::Triangle> Triangulation::Triangles() const
{
  std::vector<int> id(this->T.size(), -1);
  int n = 0;
  for (size_t t = 0; t < this->T.size(); ++t)
  {
    if (this->T[t].Inside)
    {
      id[t] = n++;
    }
  }
  std::vector<Triangle> out;
  out.reserve(n);
  for (size_t t = 0; t < this->T.size(); ++t)
  {
    if (!this->T[t].Inside)
    {
      continue;
    }
    Triangle tri;
    tri.V = this->T[t].V;
    for (int k = 0; k < 3; ++k)
    {
      tri.N[k] = this->T[t].N[k] >= 0 ? id[this->T[t].N[k]] : -1;
      tri.Constrained[k] = this->T[t].C[k];
    }
    out.push_back(tri);
  }
  return out;
}
}
