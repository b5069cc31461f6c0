#include "aqmQuadSmoothing.h"

#include "aqmAlignmentSolve.h"
#include "aqmMeshQuality.h"
#include "aqmStatistics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

namespace aqm
{
namespace
{
/// Sweeps stop once fewer than this share of the free nodes moved.
constexpr double QuietShare = 0.01;
/// An alignment move shorter than this (unit coordinates of the node's metric frame; for a
/// boundary node, of the arc between its neighbours) is not made, and the node goes quiet.
constexpr double QuietAlignment = 3e-3;

/// A smoothing move is made when it raises the worst metric scaled Jacobian of the node's quads by
/// more than this (any gain at all while that worst quad is inverted or degenerate). With any gain
/// at all, on a nearly regular mesh most nodes moved in every sweep for changes in the last digits
/// (a million quads, one thread: 78% of the nodes in each of the 4 sweeps, 1.2 s); with this
/// one, 2.4% in the first sweep and the sweeps stop after the third (0.45 s). Measured by
/// BenchmarkMesher's cases over eight seeds against a gain of 1e-12: every figure within 0.1
/// (degrees, or in the third decimal); 1e-4 moved rect30's alignment median from 2.8 to 3.0
/// degrees.
constexpr double SmoothingGain = 3e-5;

/// Nodes in more quads than this stay where they are.
constexpr int MaxQuadsPerNode = 16;

/// The metric scaled Jacobian with the metric's frame given.
double ScaledJacobian(const std::array<Vec2, 4>& quad, const Frame& f)
{
  Vec2 u[4];
  for (int j = 0; j < 4; ++j)
  {
    u[j] = f.ToUnit(quad[j]);
  }
  return MinCornerSine(u, 4);
}

/// A row of a compressed adjacency.
struct Row
{
  const int* First;
  const int* Last;
  const int* begin() const { return First; }
  const int* end() const { return Last; }
  size_t size() const { return static_cast<size_t>(Last - First); }
  bool empty() const { return First == Last; }
};

/// A Frame without its e2, which Decompose always makes e1 rotated by +90 degrees: 32 bytes
/// instead of 48 for each quad's and each node's frame held through the sweeps.
struct CompactFrame
{
  Vec2 e1{ 1.0, 0.0 };
  double h1 = 1.0, h2 = 1.0;
  CompactFrame() = default;
  explicit CompactFrame(const Frame& f)
    : e1(f.e1)
    , h1(f.h1)
    , h2(f.h2)
  {
  }
  Frame Full() const
  {
    Frame f;
    f.e1 = this->e1;
    f.e2 = { -this->e1.y, this->e1.x };
    f.h1 = this->h1;
    f.h2 = this->h2;
    return f;
  }
};

/// A node's neighbours along the boundary: the first two, and how many there are (two on a
/// manifold boundary).
struct BoundaryLinks
{
  int Ends[2] = { -1, -1 };
  int Count = 0;
  void Add(int u)
  {
    if (this->Count < 2)
    {
      this->Ends[this->Count] = u;
    }
    ++this->Count;
  }
  int operator[](int k) const { return this->Ends[k]; }
};

/// Releases a vector's memory.
template <typename T>
void Release(std::vector<T>& v)
{
  std::vector<T>().swap(v);
}

/// Compressed rows: the items of row v are Items[Start[v]] to Items[Start[v + 1] - 1].
struct Adjacency
{
  std::vector<int> Start, Items;
  Row operator[](size_t v) const
  {
    return { this->Items.data() + this->Start[v], this->Items.data() + this->Start[v + 1] };
  }
};

/// The quads at each node, in increasing quad order (a counting sort).
Adjacency QuadsOfNodes(const std::vector<std::array<int, 4>>& quads, size_t np)
{
  Adjacency a;
  a.Start.assign(np + 1, 0);
  for (const auto& q : quads)
  {
    for (int v : q)
    {
      ++a.Start[v + 1];
    }
  }
  for (size_t v = 0; v < np; ++v)
  {
    a.Start[v + 1] += a.Start[v];
  }
  a.Items.resize(4 * quads.size());
  std::vector<int> fill(a.Start.begin(), a.Start.end() - 1);
  for (size_t q = 0; q < quads.size(); ++q)
  {
    for (int v : quads[q])
    {
      a.Items[fill[v]++] = static_cast<int>(q);
    }
  }
  return a;
}

/// Below this metric scaled Jacobian (measured as aqmMeshQuality does), a quad's free nodes get
/// the pattern search of RepairPoorQuads.
constexpr double PoorQuality = 0.5;
/// Passes of the pattern search, each over the nodes of the quads still poor and of their
/// neighbours, until one moves nothing. One pass over the poor quads' own nodes left, on 180 runs
/// (BenchmarkMesher's validity sweep), a worst metric scaled Jacobian of 0.23 (fig11, sizes x0.7,
/// seed 3) where a neighbour had to move first; five passes with the neighbours: 0.47.
constexpr int RepairPasses = 5;
/// The edge-length repair (RepairEdgeLengths) keeps every quad it touches at a metric scaled
/// Jacobian of at least LengthRepairGuard (or what it was, if lower), stops raising an edge's
/// length margin LengthRepairMargin inside the band (log units, 5%), and keeps edges within
/// LengthRepairAlignment degrees of an axis so. Measured over four seeds (BenchmarkMesher cases):
/// guard 0.6 and no margin or alignment limits gave the share in the band 0.983/0.990/0.976/1.000/
/// 0.935/0.950 (fig10/fig11/rect30/boundary_layer/holes/shock_band) but metric scaled Jacobian
/// means down to 0.906 (holes) and rect30's alignment median 2.9 to 3.6 degrees; guard 0.75 with
/// the 5% margin 0.968/0.983/0.966/0.999/0.926/0.945 (rect30's median 3.5); with the 3 degrees
/// too, 0.961/0.975/0.944/0.999/0.914/0.936 and every median the same or lower. Edges within
/// LengthRepairTolerance (the targets' 10 degrees) stay within it too: over eight seeds the 90th
/// percentile of alignment fig10 21.4 -> 20.1, fig11 13.4 -> 12.9, holes 24.2 -> 23.4, the thin
/// band 10.4 -> 10.8 degrees, rect30's metric scaled Jacobian mean 0.923 -> 0.936, the band 0.002
/// to 0.007 lower (holes 0.936 -> 0.932).
constexpr double LengthRepairGuard = 0.75;
constexpr double LengthRepairMargin = 0.05;
constexpr double LengthRepairAlignment = 3.0, LengthRepairTolerance = 10.0;

/// The node moves that end the smoothing: a pattern search on one node at a time, each step the
/// best of 8 directions (the node's frame's axes and diagonals) at 1/4, 1/8 and 1/16 of its mean
/// edge length that raises an objective, until none does (20 steps at most). Tensors and measures
/// are those of aqmMeshQuality: log-Euclidean means of the corners' tensors.
class NodeSearch
{
public:
  NodeSearch(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric, const Adjacency& quadsOf)
    : Mesh(mesh)
    , MetricAt(metric)
    , QuadsOf(quadsOf)
    , Logs(mesh.Points.size())
    , Known(mesh.Points.size(), 0)
  {
  }

  /// Every point's tensor, in parallel (for SurelyInBand and CurrentLength, from any thread).
  void ComputeAllTensors()
  {
    this->Tensors.resize(this->Mesh.Points.size());
    vtkSMPTools::For(0, static_cast<vtkIdType>(this->Mesh.Points.size()),
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType v = b; v < e; ++v)
        {
          this->Tensors[v] = this->MetricAt(this->Mesh.Points[v]);
        }
      });
  }

  /// Every point's log-tensor, in parallel; then Quality(q, -1, ...) may run on any thread.
  void ComputeAllLogs()
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(this->Mesh.Points.size()),
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType v = b; v < e; ++v)
        {
          this->Logs[v] = Log(this->MetricAt(this->Mesh.Points[v]));
          this->Known[v] = 1;
        }
      });
  }

  /// After ComputeAllTensors: the metric length of the edge from v to u as it is (log-Euclidean
  /// mean of the end tensors), writing nothing.
  double CurrentLength(int v, int u) const
  {
    const Metric m = Exp((Log(this->Tensors[v]) + Log(this->Tensors[u])) * 0.5);
    return m.Length(this->Mesh.Points[u] - this->Mesh.Points[v]);
  }

  /// After ComputeAllTensors: whether the edge from v to u, as it is, lies well inside the metric
  /// band (by `margin`, log units) in both end tensors; then it does in their log-Euclidean mean
  /// too (exactly for commuting tensors), and the exact length need not be computed.
  bool SurelyInBand(int v, int u, double margin) const
  {
    const Vec2 d = this->Mesh.Points[u] - this->Mesh.Points[v];
    const double lo = std::exp(margin) * M_SQRT1_2, hi = std::exp(-margin) * M_SQRT2;
    const double a = this->Tensors[v].Length(d), b = this->Tensors[u].Length(d);
    return a > lo && a < hi && b > lo && b < hi;
  }

  const Metric& LogAt(int v)
  {
    if (!this->Known[v])
    {
      this->Logs[v] = Log(this->MetricAt(this->Mesh.Points[v]));
      this->Known[v] = 1;
    }
    return this->Logs[v];
  }

  /// Quad q's metric scaled Jacobian with node v at x (log-metric lv); v = -1: as it is.
  double Quality(int q, int v, Vec2 x, const Metric& lv)
  {
    const auto& ids = this->Mesh.Quads[q];
    Vec2 p[4];
    Metric l{ 0.0, 0.0, 0.0 };
    for (int j = 0; j < 4; ++j)
    {
      p[j] = ids[j] == v ? x : this->Mesh.Points[ids[j]];
      l = l + (ids[j] == v ? lv : this->LogAt(ids[j])) * 0.25;
    }
    Metric m;
    return CellMetricSine(p, 4, l, m);
  }

  /// The worst quality of v's quads with v at x.
  double WorstAt(int v, Vec2 x, const Metric& lv)
  {
    double w = 1.0;
    for (int q : this->QuadsOf[v])
    {
      w = std::min(w, this->Quality(q, v, x, lv));
    }
    return w;
  }

  /// Metric length of the edge from v at x (log-metric lv) to u.
  double EdgeLength(int v, Vec2 x, const Metric& lv, int u)
  {
    const Metric m = Exp((lv + this->LogAt(u)) * 0.5);
    return m.Length(this->Mesh.Points[u] - x);
  }

  /// The edge from a node at x (log-metric lv) to u as aqmMeshQuality measures it: its angle to the
  /// nearer axis of the tensors' log-Euclidean mean (negative where that is isotropic) and whether
  /// its metric length is in the band [1/sqrt 2, sqrt 2].
  std::pair<double, bool> EdgeAt(Vec2 x, const Metric& lv, int u)
  {
    const Metric m = Exp((lv + this->LogAt(u)) * 0.5);
    const Vec2 d = this->Mesh.Points[u] - x;
    const double l = m.Length(d);
    const Frame f = Decompose(m);
    return { f.Isotropic() ? -1.0 : AngleToAxes(d, f), l >= M_SQRT1_2 && l <= M_SQRT2 };
  }

  /// Moves v while objective(x, log-metric at x) rises; returns the number of steps.
  int Search(int v, const std::function<double(Vec2, const Metric&)>& objective)
  {
    double length = 0.0;
    for (int q : this->QuadsOf[v])
    {
      const auto& ids = this->Mesh.Quads[q];
      const int j = static_cast<int>(std::find(ids.begin(), ids.end(), v) - ids.begin());
      length += Norm(this->Mesh.Points[ids[(j + 1) % 4]] - this->Mesh.Points[v]);
    }
    length /= static_cast<double>(this->QuadsOf[v].size());
    double best = objective(this->Mesh.Points[v], this->LogAt(v));
    int steps = 0;
    for (; steps < 20; ++steps)
    {
      const Frame f = Decompose(Exp(this->LogAt(v)));
      const Vec2 from = this->Mesh.Points[v];
      Vec2 bestX = from;
      Metric bestL = this->LogAt(v);
      for (double s : { 0.25, 0.125, 0.0625 })
      {
        for (int d = 0; d < 8; ++d)
        {
          const double a = d * M_PI / 4.0;
          const Vec2 x = from + (s * length) * (std::cos(a) * f.e1 + std::sin(a) * f.e2);
          const Metric lx = Log(this->MetricAt(x));
          const double value = objective(x, lx);
          if (value > best + 1e-9)
          {
            best = value;
            bestX = x;
            bestL = lx;
          }
        }
        if (bestX.x != from.x || bestX.y != from.y)
        {
          break;
        }
      }
      if (bestX.x == from.x && bestX.y == from.y)
      {
        break;
      }
      this->Mesh.Points[v] = bestX;
      this->Logs[v] = bestL;
    }
    return steps;
  }

private:
  MixedMesh& Mesh;
  const std::function<Metric(Vec2)>& MetricAt;
  const Adjacency& QuadsOf;
  std::vector<Metric> Logs, Tensors;
  std::vector<char> Known;
};

/// The pattern search on poor quads (see SmoothQuads): over the free nodes of the quads around
/// those listed in `candidates` whose quality is below PoorQuality, and of their neighbours, in
/// passes (RepairPasses), each move raising the node's worst quad.
int RepairPoorQuads(NodeSearch& search, const MixedMesh& mesh, const Adjacency& quadsOf,
  const std::vector<char>& movable, const std::vector<int>& candidates)
{
  // Candidate quads and their neighbours (quads sharing a node): a poor quad's best corner moves
  // may need room that only a neighbour's move makes.
  std::vector<int> watched;
  {
    std::vector<char> seen(mesh.Quads.size(), 0);
    for (int q : candidates)
    {
      for (int v : mesh.Quads[q])
      {
        for (int r : quadsOf[v])
        {
          if (!seen[r])
          {
            seen[r] = 1;
            watched.push_back(r);
          }
        }
      }
    }
    std::sort(watched.begin(), watched.end());
  }
  int moves = 0;
  for (int pass = 0; pass < RepairPasses; ++pass)
  {
    // The free nodes of the poor quads and of the quads around them.
    std::vector<int> nodes;
    for (int q : watched)
    {
      if (search.Quality(q, -1, Vec2{ 0.0, 0.0 }, Metric{}) < PoorQuality)
      {
        for (int v : mesh.Quads[q])
        {
          for (int r : quadsOf[v])
          {
            for (int u : mesh.Quads[r])
            {
              if (movable[u])
              {
                nodes.push_back(u);
              }
            }
          }
        }
      }
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    const int before = moves;
    for (int v : nodes)
    {
      moves += search.Search(v, [&](Vec2 x, const Metric& lx) { return search.WorstAt(v, x, lx); });
    }
    if (moves == before)
    {
      break;
    }
  }
  return moves;
}

/// The nodes next to v in its quads (its edges' other ends), once each and in increasing order;
/// returns whether each is in two of v's quads, as around an interior node of an all-quad mesh
/// (a boundary node has its two boundary neighbours in one quad each).
bool InteriorNeighbours(
  const MixedMesh& mesh, const Adjacency& quadsOf, int v, std::vector<int>& around)
{
  around.clear();
  for (int q : quadsOf[v])
  {
    const auto& ids = mesh.Quads[q];
    const int j = static_cast<int>(std::find(ids.begin(), ids.end(), v) - ids.begin());
    around.push_back(ids[(j + 1) % 4]);
    around.push_back(ids[(j + 3) % 4]);
  }
  std::sort(around.begin(), around.end());
  bool interior = around.size() % 2 == 0;
  for (size_t i = 0; interior && i < around.size(); i += 2)
  {
    interior = around[i] == around[i + 1];
  }
  around.erase(std::unique(around.begin(), around.end()), around.end());
  return interior;
}

/// Quads below this metric scaled Jacobian (the quality targets' minimum) get the edge rotations
/// of RotatePoorQuadEdges.
constexpr double RotationFloor = 0.3;
/// A rotation is made only when it raises the worst of its two quads by this much.
constexpr double RotationGain = 0.05;
/// Passes of rotations, each followed by the pattern search.
constexpr int RotationPasses = 3;

/// One pass of edge rotations (see RotatePoorQuadEdges): the quads made, appended to `made` in
/// pairs.
void RotationPass(NodeSearch& search, MixedMesh& mesh, const Adjacency& quadsOf,
  const std::vector<int>& poor, std::vector<int>& made)
{
  // Nodes of the hexagons already cut again in this pass: their adjacency is out of date.
  std::vector<char> locked(mesh.Points.size(), 0);
  auto isEdge = [&](int u, int w)
  {
    for (int q : quadsOf[u])
    {
      const auto& ids = mesh.Quads[q];
      const int j = static_cast<int>(std::find(ids.begin(), ids.end(), u) - ids.begin());
      if (ids[(j + 1) % 4] == w || ids[(j + 3) % 4] == w)
      {
        return true;
      }
    }
    return false;
  };
  for (const int q : poor)
  {
    const double own = search.Quality(q, -1, Vec2{ 0.0, 0.0 }, Metric{});
    // A quad that is not strictly convex is left as it is: the mesh is then invalid, and the
    // quad mesher makes it again with the limit along curved walls lowered (folds at the walls),
    // which gave better meshes than rotations making it valid (random seed 184: a worst metric
    // scaled Jacobian of 0.39 against 0.06).
    if (own >= RotationFloor || own <= 0.0)
    {
      continue;
    }
    double best = -2.0;
    int bestR = -1;
    std::array<int, 4> bestA{}, bestB{};
    for (int k = 0; k < 4; ++k)
    {
      const auto& qi = mesh.Quads[q];
      const int a = qi[k], b = qi[(k + 1) % 4];
      // The other quad at edge (a, b), where it runs from b to a.
      int r = -1, j = 0;
      for (int c : quadsOf[a])
      {
        const auto& ids = mesh.Quads[c];
        for (int i = 0; i < 4 && c != q; ++i)
        {
          if (ids[i] == b && ids[(i + 1) % 4] == a)
          {
            r = c;
            j = i;
          }
        }
      }
      if (r < 0)
      {
        continue;
      }
      const auto& ri = mesh.Quads[r];
      // The hexagon, counter-clockwise; the edge is its diagonal h[0]-h[3].
      const int h[6] = { b, qi[(k + 2) % 4], qi[(k + 3) % 4], a, ri[(j + 2) % 4], ri[(j + 3) % 4] };
      bool usable = true;
      for (int i = 0; i < 6 && usable; ++i)
      {
        usable = !locked[h[i]];
        for (int l = 0; l < i && usable; ++l)
        {
          usable = h[i] != h[l];
        }
      }
      if (!usable)
      {
        continue;
      }
      const double before = std::min(own, search.Quality(r, -1, Vec2{ 0.0, 0.0 }, Metric{}));
      if (before <= 0.0)
      {
        continue;
      }
      for (int o = 1; o <= 2; ++o)
      {
        if (isEdge(h[o], h[o + 3]))
        {
          continue;
        }
        const std::array<int, 4> first{ h[o], h[o + 1], h[o + 2], h[o + 3] };
        const std::array<int, 4> second{ h[(o + 3) % 6], h[(o + 4) % 6], h[(o + 5) % 6], h[o] };
        const std::array<int, 4> keepQ = mesh.Quads[q], keepR = mesh.Quads[r];
        mesh.Quads[q] = first;
        mesh.Quads[r] = second;
        const double after = std::min(search.Quality(q, -1, Vec2{ 0.0, 0.0 }, Metric{}),
          search.Quality(r, -1, Vec2{ 0.0, 0.0 }, Metric{}));
        mesh.Quads[q] = keepQ;
        mesh.Quads[r] = keepR;
        // Both strictly convex (in metric space, so in physical space too): an interior node at
        // an end of the old edge keeps three quads at least, as two convex quads cannot close
        // around a node.
        if (after > 0.0 && after > before + RotationGain && after > best)
        {
          best = after;
          bestR = r;
          bestA = first;
          bestB = second;
        }
      }
    }
    if (bestR >= 0)
    {
      for (const auto* quad : { &mesh.Quads[q], &mesh.Quads[bestR] })
      {
        for (int v : *quad)
        {
          locked[v] = 1;
        }
      }
      mesh.Quads[q] = bestA;
      mesh.Quads[bestR] = bestB;
      made.push_back(q);
      made.push_back(bestR);
    }
  }
}

/// The alignment repair (RepairAlignmentCount): edges within AlignedAngle degrees of an axis are
/// aligned (the quality targets' tolerance); nodes with an edge further off move; edges within
/// KeptAngle stay so; edges no further off than the mesh's 90th percentile at the start go no
/// further off than they were (or than AlignedAngle), those further off than it may go anywhere
/// (AnyAngle: an angle to the nearer axis is at most 45 degrees); their quads keep a metric
/// scaled Jacobian of min(AngleRepairGuard, their worst before), the alignment sweeps' guard; up
/// to AngleRepairSweeps sweeps.
constexpr double AlignedAngle = 10.0, KeptAngle = 3.0, AnyAngle = 90.0;
/// Anisotropy (relative difference of the sizes) from which a node's axes count as clear in
/// StartPercentile: 1000 times the isotropy tolerance.
constexpr double ClearAnisotropy = 1000.0 * IsotropyTolerance;
constexpr double AngleRepairGuard = 0.6;
constexpr int AngleRepairSweeps = 8;

/// How far inside the metric band [1/sqrt 2, sqrt 2] a length is, in log terms (negative outside).
double BandMargin(double length)
{
  const double l = std::log(std::max(length, 1e-300));
  return std::min(l + 0.5 * std::log(2.0), 0.5 * std::log(2.0) - l);
}

/// Edge-length repair: each free node with an edge outside the metric band moves while that raises
/// the smallest band margin of its edges (up to LengthRepairMargin inside the band), its worst quad
/// staying at least min(its value before, LengthRepairGuard) and every edge within
/// LengthRepairAlignment of an axis staying so; in passes (RepairPasses) while a pass moves a node.
int RepairEdgeLengths(NodeSearch& search, const MixedMesh& mesh, const Adjacency& neighbours,
  const std::vector<char>& movable)
{
  const size_t np = mesh.Points.size();
  search.ComputeAllTensors();
  auto marginAt = [&](int v, Row around, Vec2 x, const Metric& lx)
  {
    double m = 1e300;
    for (int u : around)
    {
      m = std::min(m, BandMargin(search.EdgeLength(v, x, lx, u)));
    }
    return m;
  };
  // The free nodes with an edge outside the band, found in parallel (each node writes its own
  // flag and nothing else).
  std::vector<char> check(np, 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(np),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType v = b; v < e; ++v)
      {
        if (!movable[v])
        {
          continue;
        }
        const int n = static_cast<int>(v);
        const Row around = neighbours[v];
        for (int u : around)
        {
          if (!search.SurelyInBand(n, u, 0.05) && BandMargin(search.CurrentLength(n, u)) < 0.0)
          {
            check[v] = 1;
            break;
          }
        }
      }
    });
  int moves = 0;
  for (int pass = 0; pass < RepairPasses; ++pass)
  {
    // Nodes next to one that moved are checked again in the next pass.
    std::vector<char> next(np, 0);
    bool moved = false;
    for (size_t v = 0; v < np; ++v)
    {
      if (!check[v])
      {
        continue;
      }
      const int n = static_cast<int>(v);
      const Row around = neighbours[v];
      auto margin = [&](Vec2 x, const Metric& lx) { return marginAt(n, around, x, lx); };
      if (margin(mesh.Points[v], search.LogAt(n)) >= 0.0)
      {
        continue;
      }
      const double floor =
        std::min(search.WorstAt(n, mesh.Points[v], search.LogAt(n)), LengthRepairGuard);
      // Edges within LengthRepairAlignment of an axis stay so, and those within
      // LengthRepairTolerance within it.
      std::vector<int> aligned;
      auto angleOf = [&](Vec2 x, const Metric& lx, int u)
      {
        // Where the mean is isotropic (a region oriented by the cross field, aqmCrossField.h),
        // its decomposition's axes are noise: across a line where the field's e1 turns by 90
        // degrees the two ends' perturbations cancel. The node's own axes are the field's.
        Frame f = Decompose(Exp((lx + search.LogAt(u)) * 0.5));
        if (f.Isotropic())
        {
          f = Decompose(Exp(lx));
        }
        const Vec2 d = mesh.Points[u] - x;
        const double l = Norm(d);
        const double c = std::max(std::fabs(Dot(d, f.e1)), std::fabs(Dot(d, f.e2))) / l;
        // A NaN (a metric that is not finite at x) fails every guard.
        return c >= 0.0 ? std::acos(std::min(1.0, c)) * 180.0 / M_PI
                        : std::numeric_limits<double>::infinity();
      };
      std::vector<int> near;
      for (int u : around)
      {
        const double a0 = angleOf(mesh.Points[v], search.LogAt(n), u);
        if (a0 <= LengthRepairAlignment)
        {
          aligned.push_back(u);
        }
        else if (a0 <= LengthRepairTolerance)
        {
          near.push_back(u);
        }
      }
      const int steps = search.Search(n,
        [&](Vec2 x, const Metric& lx)
        {
          if (search.WorstAt(n, x, lx) < floor)
          {
            return -1e300;
          }
          for (int u : aligned)
          {
            if (angleOf(x, lx, u) > LengthRepairAlignment)
            {
              return -1e300;
            }
          }
          for (int u : near)
          {
            if (angleOf(x, lx, u) > LengthRepairTolerance)
            {
              return -1e300;
            }
          }
          return std::min(margin(x, lx), LengthRepairMargin);
        });
      if (steps > 0)
      {
        moves += steps;
        moved = true;
        next[v] = 1;
        for (int u : around)
        {
          next[u] = movable[u];
        }
      }
    }
    if (!moved)
    {
      break;
    }
    check.swap(next);
  }
  return moves;
}

/// The free nodes (colour >= 0) that the global solve moves on a mesh past its MaxNodes free
/// nodes (GlobalAlignmentOptions::WindowRings): from the ends of the edges more than
/// WindowSeedDegrees off the metric's axes (the metric at the edge's midpoint) with an end that
/// is `movable` (an interior node: an edge between two boundary nodes keeps its angle), the worst
/// first, ring by ring through the mesh's edges, up to WindowRings rings and MaxNodes nodes; none
/// where the 90th percentile of every edge's angle (as aqmMeshQuality measures it, but for the
/// metric taken at the midpoint) is within WindowFromDegrees.
std::vector<char> AlignmentWindow(const MixedMesh& mesh, const std::function<Metric(Vec2)>& metric,
  const Adjacency& neighbours, const std::vector<int>& colour, const std::vector<char>& movable,
  const GlobalAlignmentOptions& options)
{
  const size_t np = mesh.Points.size();
  // Each edge's angle, once, in the row of its lower end; then each node's worst.
  std::vector<float> angle(neighbours.Items.size(), -1.0f);
  vtkSMPTools::For(0, static_cast<vtkIdType>(np),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType v = b; v < e; ++v)
      {
        for (int i = neighbours.Start[v]; i < neighbours.Start[v + 1]; ++i)
        {
          const int u = neighbours.Items[i];
          if (u < v)
          {
            continue;
          }
          const Frame f = Decompose(metric(0.5 * (mesh.Points[u] + mesh.Points[v])));
          if (!f.Isotropic())
          {
            angle[i] = static_cast<float>(AngleToAxes(mesh.Points[u] - mesh.Points[v], f));
          }
        }
      }
    });
  std::vector<char> window(np, 0);
  {
    std::vector<double> angles;
    for (float a : angle)
    {
      if (a >= 0.0f)
      {
        angles.push_back(a);
      }
    }
    if (Percentile(std::move(angles), 0.9) <= options.WindowFromDegrees)
    {
      return window;
    }
  }
  std::vector<float> worst(np, -1.0f);
  for (size_t v = 0; v < np; ++v)
  {
    for (int i = neighbours.Start[v]; i < neighbours.Start[v + 1]; ++i)
    {
      const size_t u = static_cast<size_t>(neighbours.Items[i]);
      if (u > v && angle[i] > options.WindowSeedDegrees && (movable[u] || movable[v]))
      {
        worst[v] = std::max(worst[v], angle[i]);
        worst[u] = std::max(worst[u], angle[i]);
      }
    }
  }
  Release(angle);
  std::vector<int> ring;
  for (size_t v = 0; v < np; ++v)
  {
    if (colour[v] >= 0 && worst[v] >= 0.0f)
    {
      ring.push_back(static_cast<int>(v));
    }
  }
  std::stable_sort(ring.begin(), ring.end(), [&](int a, int b) { return worst[a] > worst[b]; });
  size_t count = std::min(ring.size(), options.MaxNodes);
  ring.resize(count);
  for (int v : ring)
  {
    window[v] = 1;
  }
  std::vector<int> next;
  for (int r = 0; r < options.WindowRings && count < options.MaxNodes && !ring.empty(); ++r)
  {
    next.clear();
    for (int v : ring)
    {
      for (int u : neighbours[v])
      {
        if (colour[u] >= 0 && !window[u] && count < options.MaxNodes)
        {
          window[u] = 1;
          ++count;
          next.push_back(u);
        }
      }
    }
    ring.swap(next);
  }
  return window;
}
}

double MetricScaledJacobian(const std::array<Vec2, 4>& quad, const Metric& m)
{
  return ScaledJacobian(quad, Decompose(m));
}

int SmoothQuads(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric, int iterations,
  const Domain* domain, double featureAngle, const std::function<void(double)>& progress,
  const AlignmentOptions& alignment, bool repairLengths, GlobalAlignmentReport* report)
{
  const size_t np = mesh.Points.size();
  // Node-to-quad incidences and node neighbours in compressed rows; an edge met once (one quad) is
  // on the boundary, its nodes fixed unless they slide.
  const Adjacency quadsOf = QuadsOfNodes(mesh.Quads, np);
  std::vector<char> fixed(np, 0), sliding(np, 0);
  std::vector<BoundaryLinks> boundaryNeighbours(np);
  Adjacency neighbours;
  neighbours.Start.assign(np + 1, 0);
  // Interior nodes of an all-quad mesh have as many neighbours as quads, boundary ones one more.
  neighbours.Items.reserve(quadsOf.Items.size() + quadsOf.Items.size() / 16 + 16);
  {
    std::vector<int> raw;
    for (size_t v = 0; v < np; ++v)
    {
      raw.clear();
      for (int i = quadsOf.Start[v]; i < quadsOf.Start[v + 1]; ++i)
      {
        const auto& ids = mesh.Quads[quadsOf.Items[i]];
        const int j =
          static_cast<int>(std::find(ids.begin(), ids.end(), static_cast<int>(v)) - ids.begin());
        raw.push_back(ids[(j + 1) % 4]);
        raw.push_back(ids[(j + 3) % 4]);
      }
      std::sort(raw.begin(), raw.end());
      for (size_t i = 0; i < raw.size();)
      {
        size_t j = i;
        while (j < raw.size() && raw[j] == raw[i])
        {
          ++j;
        }
        neighbours.Items.push_back(raw[i]);
        if (j - i == 1)
        {
          fixed[v] = 1;
          boundaryNeighbours[v].Add(raw[i]);
        }
        i = j;
      }
      neighbours.Start[v + 1] = static_cast<int>(neighbours.Items.size());
    }
  }
  // Boundary nodes: their place on the input loops (loop, arc length); all but the corners slide.
  std::vector<int> loopOf(np, -1);
  std::vector<double> arcOf(np, 0.0);
  std::vector<std::vector<double>> loopArc;
  if (domain)
  {
    const auto& loops = domain->GetLoops();
    for (const Loop& l : loops)
    {
      std::vector<double> s(l.size() + 1, 0.0);
      for (size_t k = 0; k < l.size(); ++k)
      {
        s[k + 1] = s[k] + Norm(l[(k + 1) % l.size()] - l[k]);
      }
      loopArc.push_back(s);
    }
    std::vector<std::vector<char>> corner(loops.size());
    for (size_t l = 0; l < loops.size(); ++l)
    {
      corner[l].assign(loops[l].size(), 0);
      for (int c : domain->Corners(static_cast<int>(l), featureAngle))
      {
        corner[l][c] = 1;
      }
    }
    const double tol = 1e-9 * Norm(domain->GetHi() - domain->GetLo());
    for (size_t v = 0; v < np; ++v)
    {
      if (boundaryNeighbours[v].Count != 2)
      {
        continue;
      }
      const Domain::BoundaryPoint b = domain->Nearest(mesh.Points[v], tol);
      if (b.Loop < 0)
      {
        continue;
      }
      const int l = b.Loop, k = b.Index;
      const Loop& loop = loops[l];
      const int k1 = (k + 1) % static_cast<int>(loop.size());
      loopOf[v] = l;
      arcOf[v] = loopArc[l][k] + b.T * (loopArc[l][k + 1] - loopArc[l][k]);
      const bool atCorner = (b.T == 0.0 && corner[l][k]) || (b.T == 1.0 && corner[l][k1]) ||
        (Norm(mesh.Points[v] - loop[k]) <= tol && corner[l][k]) ||
        (Norm(mesh.Points[v] - loop[k1]) <= tol && corner[l][k1]);
      const double best = b.Distance;
      // A node on an interface is shared with the region beyond (aqmRegions.h), one on a periodic
      // boundary has its partner across the domain (aqmPeriodic.h): it stays.
      if (best <= tol && !atCorner && !domain->Held(l, k))
      {
        fixed[v] = 0;
        sliding[v] = 1;
      }
    }
  }
  // The segment of loop l that holds arc length s (in [0, the loop's length)).
  auto segmentAt = [&](int l, double s)
  {
    const auto& arc = loopArc[l];
    const size_t k = static_cast<size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
    return std::min(std::max<size_t>(k, 1), domain->GetLoops()[l].size()) - 1;
  };
  // The point at arc length s of loop l.
  auto onLoop = [&](int l, double s)
  {
    const Loop& loop = domain->GetLoops()[l];
    const auto& arc = loopArc[l];
    const double length = arc.back();
    s = std::fmod(s, length);
    if (s < 0.0)
    {
      s += length;
    }
    const size_t k = segmentAt(l, s);
    const double span = arc[k + 1] - arc[k];
    const double f = span > 0.0 ? (s - arc[k]) / span : 0.0;
    return loop[k] + f * (loop[(k + 1) % loop.size()] - loop[k]);
  };
  // The arc between the two boundary neighbours of v that holds v: its start and its length.
  auto slideArc = [&](int v, double& from, double& span)
  {
    const double length = loopArc[loopOf[v]].back();
    auto forward = [&](double a, double b) { return std::fmod(b - a + 2.0 * length, length); };
    const int a = boundaryNeighbours[v][0], b = boundaryNeighbours[v][1];
    const double sa = arcOf[a], sb = arcOf[b], sv = arcOf[v];
    // The arc from a forward to b contains v, or the one from b forward to a does.
    const bool ab = forward(sa, sv) <= forward(sa, sb);
    from = ab ? sa : sb;
    span = ab ? forward(sa, sb) : forward(sb, sa);
  };
  // Half way along the loop between the two boundary neighbours, on the side of v.
  auto slideTarget = [&](int v, double& s)
  {
    double from = 0.0, span = 0.0;
    slideArc(v, from, span);
    s = std::fmod(from + 0.5 * span, loopArc[loopOf[v]].back());
    return onLoop(loopOf[v], s);
  };
  for (const auto& t : mesh.Triangles)
  {
    for (int v : t)
    {
      fixed[v] = 1; // smoothing is for all-quad meshes; leave mixed elements alone
    }
  }
  // The metric's frame at each quad's centroid and the quad's metric scaled Jacobian in it: both
  // refreshed at the start of every sweep for the quads that can have changed (those with an active
  // node; nodes move little), the quality also after every move.
  std::vector<CompactFrame> frames(mesh.Quads.size());
  std::vector<double> quality(mesh.Quads.size(), 1.0);
  auto corners = [&](int q)
  {
    const auto& ids = mesh.Quads[q];
    return std::array<Vec2, 4>{ { mesh.Points[ids[0]], mesh.Points[ids[1]], mesh.Points[ids[2]],
      mesh.Points[ids[3]] } };
  };
  auto updateFrames = [&](const std::vector<char>& active)
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(mesh.Quads.size()),
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType q = b; q < e; ++q)
        {
          const auto& ids = mesh.Quads[q];
          if (!(active[ids[0]] || active[ids[1]] || active[ids[2]] || active[ids[3]]))
          {
            continue;
          }
          const std::array<Vec2, 4> x = corners(static_cast<int>(q));
          const Frame f = Decompose(metric(0.25 * (x[0] + x[1] + x[2] + x[3])));
          frames[q] = CompactFrame(f);
          quality[q] = ScaledJacobian(x, f);
        }
      });
  };
  // The worst quality of v's quads as cached, and as it is with v where it is now (into `out`).
  auto cachedWorst = [&](int v)
  {
    double w = 1.0;
    for (int q : quadsOf[v])
    {
      w = std::min(w, quality[q]);
    }
    return w;
  };
  auto worst = [&](int v, double* out)
  {
    double w = 1.0;
    int i = 0;
    for (int q : quadsOf[v])
    {
      out[i] = ScaledJacobian(corners(q), frames[q].Full());
      w = std::min(w, out[i++]);
    }
    return w;
  };
  // Colour the free nodes so that two nodes of a colour share no quad: each colour then moves in
  // parallel, and the result does not depend on the thread count (greedy colouring in node order).
  std::vector<int> colour(np, -1);
  int colours = 0;
  {
    std::vector<int> stamp;
    for (size_t v = 0; v < np; ++v)
    {
      if (fixed[v] || neighbours[v].empty() || quadsOf[v].size() > MaxQuadsPerNode)
      {
        continue;
      }
      stamp.clear();
      for (int q : quadsOf[v])
      {
        for (int w : mesh.Quads[q])
        {
          if (colour[w] >= 0)
          {
            stamp.push_back(colour[w]);
          }
        }
      }
      int c = 0;
      while (std::find(stamp.begin(), stamp.end(), c) != stamp.end())
      {
        ++c;
      }
      colour[v] = c;
      colours = std::max(colours, c + 1);
    }
  }
  std::vector<std::vector<int>> byColour(colours);
  size_t free = 0;
  for (size_t v = 0; v < np; ++v)
  {
    if (colour[v] >= 0)
    {
      byColour[colour[v]].push_back(static_cast<int>(v));
      ++free;
    }
  }
  // Only nodes near a move of the previous sweep can gain anything in the next one.
  std::vector<char> active(np, 1), next(np, 0);
  int moves = 0;
  // Alignment sweeps first (every node active in each), then the smoothing sweeps.
  std::vector<Vec2> start = mesh.Points;
  std::vector<CompactFrame> nodeFrames(alignment.Sweeps > 0 ? np : 0);
  const int sweeps = alignment.Sweeps + iterations;
  for (int it = 0; it < sweeps; ++it)
  {
    const bool aligning = it < alignment.Sweeps;
    if (it == alignment.Sweeps)
    {
      std::fill(active.begin(), active.end(), 1);
      Release(start);
      Release(nodeFrames);
    }
    // During the alignment, nodes move by fractions of an edge: the frames of its first sweep
    // serve all of them (refreshed for every quad when the smoothing starts).
    if (it == 0 || !aligning)
    {
      updateFrames(active);
    }
    if (it == 0 && aligning)
    {
      vtkSMPTools::For(0, static_cast<vtkIdType>(np),
        [&](vtkIdType b, vtkIdType e)
        {
          for (vtkIdType v = b; v < e; ++v)
          {
            nodeFrames[v] = CompactFrame(Decompose(metric(mesh.Points[v])));
          }
        });
    }
    int moved = 0;
    std::fill(next.begin(), next.end(), 0);
    for (const auto& nodes : byColour)
    {
      std::vector<char> accepted(nodes.size(), 0);
      vtkSMPTools::For(0, static_cast<vtkIdType>(nodes.size()),
        [&](vtkIdType b, vtkIdType e)
        {
          for (vtkIdType k = b; k < e; ++k)
          {
            const int v = nodes[k];
            if (!active[v])
            {
              continue;
            }
            const Vec2 old = mesh.Points[v];
            const double before = cachedWorst(v);
            double trial[MaxQuadsPerNode];
            // Keeps the move: v's quads get the qualities of the trial.
            auto accept = [&]()
            {
              accepted[k] = 1;
              int i = 0;
              for (int q : quadsOf[v])
              {
                quality[q] = trial[i++];
              }
            };
            if (sliding[v] && aligning)
            {
              // A boundary node ends a row or a column of the lattice: it slides to where its one
              // interior edge lies along the nearer metric axis (the frame at the interior end),
              // within the middle half of the arc between its boundary neighbours.
              int inner = -1, count = 0;
              for (int u : neighbours[v])
              {
                if (u != boundaryNeighbours[v][0] && u != boundaryNeighbours[v][1])
                {
                  inner = u;
                  ++count;
                }
              }
              if (count != 1)
              {
                continue;
              }
              const Vec2 xi = mesh.Points[inner];
              const Frame f = colour[inner] >= 0 && !sliding[inner] ? nodeFrames[inner].Full()
                                                                    : Decompose(metric(xi));
              const Vec2 d = old - xi;
              const Vec2 axis = std::fabs(Dot(d, f.e1)) >= std::fabs(Dot(d, f.e2)) ? f.e1 : f.e2;
              const int l = loopOf[v];
              double from = 0.0, span = 0.0;
              slideArc(v, from, span);
              auto side = [&](double t) { return Cross(axis, onLoop(l, t) - xi); };
              double lo = from + 0.25 * span, hi = from + 0.75 * span;
              const double glo = side(lo);
              if ((glo > 0.0) == (side(hi) > 0.0))
              {
                continue;
              }
              for (int i = 0; i < 40; ++i)
              {
                const double mid = 0.5 * (lo + hi);
                ((side(mid) > 0.0) == (glo > 0.0) ? lo : hi) = mid;
              }
              const double sNew = 0.5 * (lo + hi);
              const double length = loopArc[l].back();
              double ds = sNew - arcOf[v];
              ds -= length * std::round(ds / length);
              if (std::fabs(ds) < QuietAlignment * span)
              {
                continue;
              }
              mesh.Points[v] = onLoop(l, sNew);
              if (worst(v, trial) >= std::min(before, alignment.Guard))
              {
                accept();
                arcOf[v] = std::fmod(std::fmod(sNew, length) + length, length);
              }
              else
              {
                mesh.Points[v] = old;
              }
              continue;
            }
            if (sliding[v])
            {
              // Along the boundary: the point half way between the boundary neighbours, or the
              // point half way to it along the boundary.
              double s = 0.0;
              const Vec2 full = slideTarget(v, s);
              const int l = loopOf[v];
              const double length = loopArc[l].back();
              double ds = s - arcOf[v];
              ds -= length * std::round(ds / length);
              for (double step : { 1.0, 0.5 })
              {
                const double sNew = arcOf[v] + step * ds;
                mesh.Points[v] = step == 1.0 ? full : onLoop(l, sNew);
                if (worst(v, trial) > before + (before > 0.0 ? SmoothingGain : 1e-12))
                {
                  accept();
                  arcOf[v] = std::fmod(sNew + length, length);
                  break;
                }
                mesh.Points[v] = old;
              }
              continue;
            }
            if (aligning)
            {
              // Each edge of v should be a lattice edge: in v's metric frame, along its nearer
              // axis, of unit length in both its nodes' units (below). Each neighbour u proposes
              // x_u minus that ideal edge; per metric axis, the proposals are weighted by what
              // their error costs: 1 along the edge (its metric length), Weight times the squared
              // physical slope across it (its physical angle to the axis: aspect^2 for a short
              // edge, 1/aspect^2 for a long one). Plus a weak pull to where v was before the
              // alignment.
              const Frame f = nodeFrames[v].Full();
              const double aspect2 = f.Aspect() * f.Aspect();
              const Vec2 y0 = f.ToUnit(start[v]);
              double sum[2] = { alignment.Anchor * y0.x, alignment.Anchor * y0.y };
              double weight[2] = { alignment.Anchor, alignment.Anchor };
              for (int u : neighbours[v])
              {
                const Vec2 yu = f.ToUnit(mesh.Points[u]);
                const Vec2 d = yu - f.ToUnit(old);
                const bool along1 = std::fabs(d.x) >= std::fabs(d.y); // a long edge
                // Its length is a unit in both nodes' units, as in the packing's forces: the
                // harmonic mean of its lengths in v's and in u's units is 1 (Euclidean lengths
                // here, the L^4 distance there: the same for an edge along an axis).
                double unit = 1.0;
                const Vec2 e = mesh.Points[u] - old;
                const double lv = Norm(f.ToUnit(e)), lu = Norm(nodeFrames[u].Full().ToUnit(e));
                if (lv > 0.0 && lu > 0.0)
                {
                  const double r = lu / lv;
                  unit = (1.0 + r) / (2.0 * r);
                }
                const Vec2 ideal = along1 ? Vec2{ d.x >= 0.0 ? unit : -unit, 0.0 }
                                          : Vec2{ 0.0, d.y >= 0.0 ? unit : -unit };
                const double across = alignment.Weight * (along1 ? 1.0 / aspect2 : aspect2);
                const double c[2] = { along1 ? 1.0 : across, along1 ? across : 1.0 };
                sum[0] += c[0] * (yu.x - ideal.x);
                sum[1] += c[1] * (yu.y - ideal.y);
                weight[0] += c[0];
                weight[1] += c[1];
              }
              const Vec2 y{ sum[0] / weight[0], sum[1] / weight[1] };
              const Vec2 y1 = f.ToUnit(old);
              // A node already where its edges want it stays (and goes quiet).
              if (std::max(std::fabs(y.x - y1.x), std::fabs(y.y - y1.y)) < QuietAlignment)
              {
                continue;
              }
              const Vec2 target = f.FromUnit(y);
              // Accepted while v's worst quad stays above the guard (or does not get worse).
              const double floor = std::min(before, alignment.Guard);
              for (double step : { 1.0, 0.5 })
              {
                mesh.Points[v] = old + step * (target - old);
                if (worst(v, trial) >= floor)
                {
                  accept();
                  break;
                }
                mesh.Points[v] = old;
              }
              continue;
            }
            Vec2 target{ 0.0, 0.0 };
            for (int n : neighbours[v])
            {
              target = target + mesh.Points[n];
            }
            target = (1.0 / neighbours[v].size()) * target;
            // Try the full step, then a shorter one.
            for (double step : { 1.0, 0.5 })
            {
              mesh.Points[v] = old + step * (target - old);
              if (worst(v, trial) > before + (before > 0.0 ? SmoothingGain : 1e-12))
              {
                accept();
                break;
              }
              mesh.Points[v] = old;
            }
          }
        });
      for (size_t k = 0; k < nodes.size(); ++k)
      {
        if (accepted[k])
        {
          ++moved;
          next[nodes[k]] = 1;
          for (int n : neighbours[nodes[k]])
          {
            next[n] = 1;
          }
        }
      }
    }
    active.swap(next);
    moves += moved;
    if (progress)
    {
      progress(static_cast<double>(it + 1) / sweeps);
    }
    // Stop smoothing when (almost) nothing moves any more.
    if (!aligning && moved <= static_cast<int>(QuietShare * free))
    {
      break;
    }
  }
  // Last, the pattern search on the nodes of poor quads (the cached quality is the smoothing's
  // own measure: a margin catches the quads the final measure finds poorer).
  if (iterations > 0)
  {
    std::vector<int> candidates;
    for (size_t q = 0; q < mesh.Quads.size(); ++q)
    {
      if (quality[q] < PoorQuality + 0.1)
      {
        candidates.push_back(static_cast<int>(q));
      }
    }
    std::vector<char> movable(np, 0);
    for (size_t v = 0; v < np; ++v)
    {
      movable[v] = colour[v] >= 0 && !sliding[v];
    }
    // The global solve's sliding nodes: the tangent of the boundary where each is, and how far it
    // may go along it (0.3 of the arc to its nearer boundary neighbour: two neighbours moving
    // towards each other keep their order).
    // (Not built where the solve would not run with them: it then runs with the boundary fixed.)
    GlobalSliding slide;
    std::vector<double> reach;
    const size_t freeNodes = static_cast<size_t>(
      std::count_if(colour.begin(), colour.end(), [](int c) { return c >= 0; }));
    // Past MaxNodes interior free nodes, the solve moves a window of them (GlobalAlignmentOptions::
    // WindowRings); `solveMovable` is `movable` within it. (Between them and MaxNodes with the
    // sliding nodes, it runs on every interior node with the boundary fixed, as without windows.)
    std::vector<char> window, solveMovable = movable;
    size_t solveNodes = freeNodes;
    const bool windowed = alignment.Global.Enabled && alignment.Global.WindowRings > 0 &&
      static_cast<size_t>(std::count(movable.begin(), movable.end(), 1)) >
        alignment.Global.MaxNodes;
    if (windowed)
    {
      window = AlignmentWindow(mesh, metric, neighbours, colour, movable, alignment.Global);
      solveNodes = static_cast<size_t>(std::count(window.begin(), window.end(), 1));
      for (size_t v = 0; v < np; ++v)
      {
        solveMovable[v] = movable[v] && window[v];
      }
    }
    if (alignment.Global.Enabled && alignment.Global.Slide && domain && solveNodes > 0 &&
      solveNodes <= alignment.Global.MaxNodes)
    {
      reach.assign(np, 0.0);
      slide.Tangent.assign(np, Vec2{ 0.0, 0.0 });
      for (size_t v = 0; v < np; ++v)
      {
        if (!sliding[v] || colour[v] < 0 || (windowed && !window[v]))
        {
          continue;
        }
        const int l = loopOf[v];
        const Loop& loop = domain->GetLoops()[l];
        const size_t k = segmentAt(l, arcOf[v]);
        const Vec2 d = loop[(k + 1) % loop.size()] - loop[k];
        const double length = loopArc[l].back();
        auto gap = [&](int u)
        {
          const double ds = std::fabs(arcOf[u] - arcOf[v]);
          return std::min(ds, length - ds);
        };
        reach[v] = 0.3 * std::min(gap(boundaryNeighbours[v][0]), gap(boundaryNeighbours[v][1]));
        if (Norm(d) > 0.0 && reach[v] > 0.0)
        {
          slide.Tangent[v] = (1.0 / Norm(d)) * d;
        }
      }
      slide.Place = [&, arcs = arcOf, loops = loopOf](int v, double t)
      { return onLoop(loops[v], arcs[v] + std::max(-reach[v], std::min(reach[v], t))); };
    }
    // The sweeps' arrays are done with: freed before the searches allocate theirs (about 100 MB
    // at a million quads).
    Release(frames);
    Release(quality);
    Release(byColour);
    Release(boundaryNeighbours);
    Release(loopOf);
    Release(arcOf);
    Release(start);
    Release(nodeFrames);
    Release(colour);
    Release(fixed);
    Release(sliding);
    Release(active);
    Release(next);
    NodeSearch search(mesh, metric, quadsOf);
    moves += RepairPoorQuads(search, mesh, quadsOf, movable, candidates);
    if (repairLengths)
    {
      moves += RepairEdgeLengths(search, mesh, neighbours, movable);
    }
    // Very last, the global alignment solve (it keeps every quad's quality and edge in the band
    // that the repairs gave).
    // Only the last attempt may repair the band (GlobalAlignmentOptions::RepairBand).
    GlobalAlignmentOptions sliding = alignment.Global;
    sliding.RepairBand = false;
    Release(window);
    if (!slide.Place || AlignGlobally(mesh, metric, solveMovable, sliding, &slide, report) == 0)
    {
      AlignGlobally(mesh, metric, solveMovable, alignment.Global, nullptr, report);
    }
    PolishAlignment(mesh, metric, solveMovable, alignment.Global, report);
    if (report && windowed)
    {
      // No window (the 90th percentile within WindowFromDegrees, or no edge off): skipped.
      report->FreeNodes = freeNodes;
      report->Skipped = solveNodes == 0;
      report->Windowed = solveNodes > 0;
      report->WindowNodes = solveNodes;
    }
  }
  return moves;
}

int RotatePoorQuadEdges(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric)
{
  if (!mesh.Triangles.empty())
  {
    return 0; // an all-quad mesh only
  }
  const size_t np = mesh.Points.size();
  const vtkIdType nq = static_cast<vtkIdType>(mesh.Quads.size());
  int rotations = 0;
  // Interior nodes, found once the first rotation is made (a rotation changes no boundary edge).
  std::vector<char> interior;
  for (int pass = 0; pass < RotationPasses; ++pass)
  {
    const Adjacency quadsOf = QuadsOfNodes(mesh.Quads, np);
    NodeSearch search(mesh, metric, quadsOf);
    search.ComputeAllLogs();
    std::vector<char> flags(mesh.Quads.size(), 0);
    vtkSMPTools::For(0, nq,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType q = b; q < e; ++q)
        {
          flags[q] =
            search.Quality(static_cast<int>(q), -1, Vec2{ 0.0, 0.0 }, Metric{}) < RotationFloor;
        }
      });
    std::vector<int> poor;
    for (vtkIdType q = 0; q < nq; ++q)
    {
      if (flags[q])
      {
        poor.push_back(static_cast<int>(q));
      }
    }
    std::vector<int> made;
    if (!poor.empty())
    {
      RotationPass(search, mesh, quadsOf, poor, made);
    }
    if (made.empty())
    {
      break;
    }
    rotations += static_cast<int>(made.size() / 2);
    // The pattern search on the new quads' interior nodes, with the adjacency they have now.
    const Adjacency after = QuadsOfNodes(mesh.Quads, np);
    if (interior.empty())
    {
      interior.resize(np);
      std::vector<int> around;
      for (size_t v = 0; v < np; ++v)
      {
        interior[v] = InteriorNeighbours(mesh, after, static_cast<int>(v), around);
      }
    }
    std::vector<char> movable(np, 0);
    for (size_t v = 0; v < np; ++v)
    {
      movable[v] = interior[v] && after[v].size() <= static_cast<size_t>(MaxQuadsPerNode);
    }
    NodeSearch moved(mesh, metric, after);
    RepairPoorQuads(moved, mesh, after, movable, made);
  }
  return rotations;
}

namespace
{
/// The 90th percentile of the edges' angles to the metric's axes, as aqmMeshQuality takes it
/// (nearest rank over the edges whose metric has axes), but at least AlignedAngle, for the
/// alignment repair. `kind` per node: 0 isotropic, 1 with axes, 2 with clear axes (anisotropic
/// well past the isotropy tolerance) in at most MaxQuadsPerNode quads. An edge between two
/// isotropic nodes has no axes (the mean of their tensors is isotropic too) and is left out.
/// Edges with a screened end are measured, and so are those with an end of kind 1 (the mean of
/// the two ends' tensors need not have its axes between theirs, nor any; a node in more quads is
/// never screened). The others are within AlignedAngle of the axes (the first look's bound) and
/// are counted. So the value is not below the percentile aqmMeshQuality measures (up to rounding
/// at the isotropy tolerance). `offNode` marks the ends of the measured edges further off than
/// AlignedAngle: every edge of a screened node is measured.
double StartPercentile(const MixedMesh& mesh, const Adjacency& quadsOf,
  const std::vector<char>& screened, const std::vector<char>& kind, NodeSearch& search,
  std::vector<char>& offNode)
{
  // In parallel, each edge once (from its smaller node): the edges to measure, and a count of
  // the others whose metric has axes.
  struct Found
  {
    std::vector<std::pair<int, int>> ToMeasure;
    size_t Counted = 0;
  };
  vtkSMPThreadLocal<Found> found;
  vtkSMPTools::For(0, static_cast<vtkIdType>(mesh.Points.size()),
    [&](vtkIdType b, vtkIdType e)
    {
      Found& mine = found.Local();
      std::vector<int> next;
      for (vtkIdType n = b; n < e; ++n)
      {
        const int v = static_cast<int>(n);
        InteriorNeighbours(mesh, quadsOf, v, next);
        for (int u : next)
        {
          if (u < v || (kind[v] == 0 && kind[u] == 0))
          {
            continue;
          }
          if (screened[v] || screened[u] || kind[v] != 2 || kind[u] != 2)
          {
            mine.ToMeasure.emplace_back(v, u);
          }
          else
          {
            ++mine.Counted;
          }
        }
      }
    });
  // The measures (the search's tensors are computed on first use, on this thread); the
  // percentile does not depend on the order.
  std::vector<double> off; // angles above AlignedAngle
  size_t measured = 0;
  offNode.assign(mesh.Points.size(), 0);
  for (Found& f : found)
  {
    measured += f.Counted;
    for (const auto& [v, u] : f.ToMeasure)
    {
      const double a = search.EdgeAt(mesh.Points[v], search.LogAt(v), u).first;
      measured += a >= 0.0;
      if (a > AlignedAngle)
      {
        off.push_back(a);
        offNode[v] = offNode[u] = 1;
      }
    }
  }
  if (measured == 0)
  {
    return AlignedAngle;
  }
  // The percentile's rank in ascending order: `above` edges lie above it.
  const size_t above = measured - 1 - NearestRank(measured, 0.9);
  if (above >= off.size())
  {
    return AlignedAngle;
  }
  std::nth_element(off.begin(), off.begin() + above, off.end(), std::greater<double>());
  return std::max(AlignedAngle, off[above]);
}
}

int RepairAlignmentCount(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric)
{
  if (!mesh.Triangles.empty() || mesh.Quads.empty())
  {
    return 0; // an all-quad mesh only
  }
  const size_t np = mesh.Points.size();
  const Adjacency quadsOf = QuadsOfNodes(mesh.Quads, np);
  // A first look, in parallel, in the end nodes' own frames: a node whose edges are all within
  // ScreenAngle of the axes of both their nodes' frames, those frames' long axes within
  // ScreenAngle of each other, is left out (the measure's frame, the log-Euclidean mean of the
  // two, lies between them). On a million quads of a uniform metric this look is what the
  // repair costs.
  constexpr double ScreenAngle = AlignedAngle / 2.0;
  const double screenCosine = std::cos(ScreenAngle * M_PI / 180.0);
  // Each node's first axis, zero where the metric is isotropic; and its kind for StartPercentile.
  std::vector<Vec2> axis(np);
  std::vector<char> kind(np, 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(np),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType v = b; v < e; ++v)
      {
        const Frame f = Decompose(metric(mesh.Points[v]));
        axis[v] = f.Isotropic() ? Vec2{ 0.0, 0.0 } : f.e1;
        const bool clear = f.h1 > f.h2 * (1.0 + ClearAnisotropy) &&
          quadsOf[v].size() <= static_cast<size_t>(MaxQuadsPerNode);
        kind[v] = f.Isotropic() ? 0 : clear ? 2 : 1;
      }
    });
  std::vector<char> screened(np, 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(np),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType v = b; v < e; ++v)
      {
        if (quadsOf[v].empty() || quadsOf[v].size() > static_cast<size_t>(MaxQuadsPerNode))
        {
          continue;
        }
        for (int q : quadsOf[v])
        {
          const auto& ids = mesh.Quads[q];
          const int j =
            static_cast<int>(std::find(ids.begin(), ids.end(), static_cast<int>(v)) - ids.begin());
          for (int u : { ids[(j + 1) % 4], ids[(j + 3) % 4] })
          {
            const Vec2 d = mesh.Points[u] - mesh.Points[v];
            // The mean's axes lie between the ends' only where their long axes are near each
            // other (not merely their nearer axes): ends whose long axes differ by more than
            // ScreenAngle are looked at in full.
            const bool both =
              (axis[v].x != 0.0 || axis[v].y != 0.0) && (axis[u].x != 0.0 || axis[u].y != 0.0);
            screened[v] = screened[v] || (both && std::fabs(Dot(axis[v], axis[u])) < screenCosine);
            for (int w : { static_cast<int>(v), u })
            {
              Frame f;
              f.e1 = axis[w];
              f.e2 = { -axis[w].y, axis[w].x };
              screened[v] = screened[v] ||
                ((f.e1.x != 0.0 || f.e1.y != 0.0) && AngleToAxes(d, f) > ScreenAngle);
            }
          }
        }
      }
    });
  NodeSearch search(mesh, metric, quadsOf);
  std::vector<char> offNode;
  const double percentile = StartPercentile(mesh, quadsOf, screened, kind, search, offNode);
  // The screened nodes that are interior, with an edge further off than AlignedAngle as the
  // measure takes it, and their neighbours.
  std::vector<int> nodes;
  std::vector<std::vector<int>> around;
  for (size_t n = 0; n < np; ++n)
  {
    if (!screened[n])
    {
      continue;
    }
    const int v = static_cast<int>(n);
    std::vector<int> corners;
    if (offNode[v] && InteriorNeighbours(mesh, quadsOf, v, corners))
    {
      nodes.push_back(v);
      around.push_back(std::move(corners));
    }
  }
  int moves = 0;
  std::vector<std::pair<double, bool>> start;
  // A node is looked at again only once a node of its quads has moved since it last was (its
  // objective reads nothing else): the same moves as sweeping every node, in the same order.
  std::vector<int> slot(np, -1);
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    slot[nodes[i]] = static_cast<int>(i);
  }
  std::vector<char> dirty(nodes.size(), 1);
  for (int sweep = 0; sweep < AngleRepairSweeps; ++sweep)
  {
    int moved = 0;
    for (size_t i = 0; i < nodes.size(); ++i)
    {
      if (!dirty[i])
      {
        continue;
      }
      dirty[i] = 0;
      const int v = nodes[i];
      const std::vector<int>& row = around[i];
      const Vec2 x0 = mesh.Points[v];
      const Metric l0 = search.LogAt(v);
      start.clear();
      bool near = false;
      for (int u : row)
      {
        start.push_back(search.EdgeAt(x0, l0, u));
        near = near || start.back().first > AlignedAngle;
      }
      if (!near)
      {
        continue;
      }
      const double floor = std::min(AngleRepairGuard, search.WorstAt(v, x0, l0));
      // More edges aligned first, then the others nearer (up to the percentile: further off they
      // do not count in it); -infinity where a guard fails: a quad below the floor, an edge
      // leaving the band, leaving KeptAngle, or, within the percentile, further off than it was
      // and than AlignedAngle (an edge beyond it may go anywhere). So no edge crosses the
      // percentile or AlignedAngle outwards, and the percentile can only fall.
      auto objective = [&](Vec2 x, const Metric& lx)
      {
        constexpr double Refused = -std::numeric_limits<double>::infinity();
        int aligned = 0;
        double excess = 0.0;
        for (size_t k = 0; k < row.size(); ++k)
        {
          const auto [angle, inBand] = search.EdgeAt(x, lx, row[k]);
          const double was = start[k].first;
          // Written so that a NaN is refused; an edge measured at the start stays measured (one
          // turned isotropic would leave the statistics).
          const double limit = was > percentile ? AnyAngle : AlignedAngle;
          if ((start[k].second && !inBand) || !(angle <= std::max(was, limit)) ||
            (was >= 0.0 && !(angle >= 0.0)) ||
            (was >= 0.0 && was <= KeptAngle && !(angle <= KeptAngle)))
          {
            return Refused;
          }
          if (angle >= 0.0 && angle <= AlignedAngle)
          {
            ++aligned;
          }
          else if (angle > AlignedAngle)
          {
            excess += std::min(angle, percentile) - AlignedAngle;
          }
        }
        return search.WorstAt(v, x, lx) >= floor ? 1000.0 * aligned - excess : Refused;
      };
      if (search.Search(v, objective) > 0)
      {
        ++moved;
        dirty[i] = 1;
        for (int q : quadsOf[v])
        {
          for (int u : mesh.Quads[q])
          {
            if (slot[u] >= 0)
            {
              dirty[slot[u]] = 1;
            }
          }
        }
      }
    }
    moves += moved;
    if (moved == 0)
    {
      break;
    }
  }
  return moves;
}

}
