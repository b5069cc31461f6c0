#include "aqmAlignmentSolve.h"

#include "aqmMeshQuality.h"
#include "aqmQuadSmoothing.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>

#include "vtkSMPTools.h"

namespace aqm
{
namespace
{
/// A quad below the guard may lose this much: it moves with its neighbours even when held, and
/// its metric, taken at its centroid, with it.
constexpr double FloorSlack = 0.01;

/// A quad's floor from its quality before: the guard, or that quality less the slack if lower,
/// but for a convex quad never below half of it, so that it stays convex (a quad of 0.005, an
/// absurd metric's sliver, could otherwise fold: 291 quads of Data/spiky_step.vtp did; the
/// smoothing's moves never take a quad below the worst before). A quad not convex before (0 or
/// less) keeps the slack, which its start always meets.
double QuadFloor(double guard, double before)
{
  return std::min(
    guard, before > 0.0 ? std::max(before - FloorSlack, 0.5 * before) : before - FloorSlack);
}
/// The largest weight holding an edge to its vector: a quad still poor with its edges held so hard
/// has its nodes held where they start (beyond it the normal equations lose their digits).
constexpr double MaxStiffness = 243.0;
/// An edge that starts in the metric band [1/sqrt 2, sqrt 2] and would leave this slightly
/// narrower one gets its length weighted three times more in the next round (up to MaxStiffness).
constexpr double BandLow = 0.72, BandHigh = 1.39;
/// Such an edge is then asked for its metric length where it starts, brought into
/// [HeldLengthLow, 1 / HeldLengthLow], instead of 1. Asked for 1 ever harder, edges of a row whose
/// count of edges does not fit its length (between the defects of a lattice whose sizes grade)
/// pushed their neighbours out in turn: on the cylinder at sizes x0.25 with no node cap, the
/// quads below their floor went from 115 in round 6 to 3002 in round 16 (whole rows of the layer
/// sliding along the wall) and no round was kept.
constexpr double HeldLengthLow = 0.8;
/// A round is kept only if at most this share of the edges left the band itself.
constexpr double MaxLeftShare = 0.01;
/// Rounds after the last that hold the nodes of the quads still poor (when no round was free of
/// them).
constexpr int RepairRounds = 8;
/// The weight holding a sliding boundary node on the boundary's tangent, per unit of its metric
/// displacement across it (the boundary takes it back there anyway).
constexpr double NormalStiffness = 30.0;

/// An edge of the mesh with what its residuals are linearised with, all taken at the start.
struct Edge
{
  int A, B;
  Frame F;      // the metric's frame at the midpoint
  Vec2 Along;   // unit vector of the axis the edge should follow (signed as the edge runs)
  double Size;  // the metric's size along it
  Vec2 Across;  // the other axis, over the edge's length (zero where the metric is isotropic)
  Vec2 Start;   // the edge vector x_B - x_A
  double Stiff; // weight holding the edge to Start (0: free)
  double LengthWeight;
  double LengthTarget;   // the metric length asked for along the axis
  double AlignmentScale; // the robust reweighting of its angle (1 while the angle is small)
  bool InBand;           // its metric length in the band where it starts
};

/// The metric length of the edge vector d in the edge's frame.
double MetricLength(const Edge& e, Vec2 d)
{
  return Norm(e.F.ToUnit(d));
}

/// A row of the least-squares system over an edge's two end nodes: w (c . (x_B - x_A) - r).
struct EdgeRow
{
  Vec2 C;
  double R, W;
};

/// The least-squares system's normal equations, accumulated an edge (all of its rows) or a node
/// at a time; only their lower triangle is stored (what the factorisation reads).
class NormalEquations
{
public:
  /// `unknown`: each node's index among the `count` free ones (-1: held at x).
  NormalEquations(
    const std::vector<int>& unknown, int count, const std::vector<Vec2>& x, size_t blocks)
    : Unknown(unknown)
    , X(x)
    , Rhs(Eigen::VectorXd::Zero(2 * count))
  {
    this->Entries.reserve(10 * blocks); // an edge couples four unknowns at most
  }

  /// Adds the squares of the rows of edge (a, b).
  void AddEdge(int a, int b, const EdgeRow* rows, int n)
  {
    // The edge's 4 x 4 block over (x_b, y_b, x_a, y_a) and its right-hand side.
    double h[4][4] = {}, g[4] = {};
    for (int k = 0; k < n; ++k)
    {
      const EdgeRow& row = rows[k];
      const double v[4] = { row.W * row.C.x, row.W * row.C.y, -row.W * row.C.x, -row.W * row.C.y };
      for (int i = 0; i < 4; ++i)
      {
        g[i] += v[i] * row.W * row.R;
        for (int j = 0; j <= i; ++j)
        {
          h[i][j] += v[i] * v[j];
        }
      }
    }
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        h[i][j] = h[j][i];
      }
    }
    // Held nodes go to the right-hand side.
    const int nodes[2] = { b, a };
    int col[4];
    double z[4];
    for (int i = 0; i < 2; ++i)
    {
      const int u = this->Unknown[nodes[i]];
      col[2 * i] = u < 0 ? -1 : 2 * u;
      col[2 * i + 1] = u < 0 ? -1 : 2 * u + 1;
      z[2 * i] = this->X[nodes[i]].x;
      z[2 * i + 1] = this->X[nodes[i]].y;
    }
    for (int i = 0; i < 4; ++i)
    {
      if (col[i] < 0)
      {
        continue;
      }
      double rhs = g[i];
      for (int j = 0; j < 4; ++j)
      {
        if (col[j] < 0)
        {
          rhs -= h[i][j] * z[j];
        }
        else if (col[j] <= col[i])
        {
          this->Entries.emplace_back(col[i], col[j], h[i][j]);
        }
      }
      this->Rhs[col[i]] += rhs;
    }
  }

  /// Adds w^2 (c . x_v - r)^2 for a free node v.
  void AddNodeRow(int v, Vec2 c, double r, double w)
  {
    const int u = this->Unknown[v];
    const int col[2] = { 2 * u, 2 * u + 1 };
    const double val[2] = { w * c.x, w * c.y };
    this->AddRow(col, val, 2, w * r);
  }

  /// Solves with `solver`, whose ordering is computed again only if `analyse` (the unknowns
  /// changed); false when the factorisation fails.
  bool Solve(
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& solver, bool analyse, Eigen::VectorXd& x)
  {
    Eigen::SparseMatrix<double> m(this->Rhs.size(), this->Rhs.size());
    m.setFromTriplets(this->Entries.begin(), this->Entries.end());
    if (analyse)
    {
      solver.analyzePattern(m);
    }
    solver.factorize(m);
    if (solver.info() != Eigen::Success)
    {
      return false;
    }
    x = solver.solve(this->Rhs);
    return solver.info() == Eigen::Success;
  }

private:
  void AddRow(const int* col, const double* val, int n, double rhs)
  {
    for (int i = 0; i < n; ++i)
    {
      this->Rhs[col[i]] += val[i] * rhs;
      for (int j = 0; j < n; ++j)
      {
        if (col[j] <= col[i])
        {
          this->Entries.emplace_back(col[i], col[j], val[i] * val[j]);
        }
      }
    }
  }

  const std::vector<int>& Unknown;
  const std::vector<Vec2>& X;
  Eigen::VectorXd Rhs;
  std::vector<Eigen::Triplet<double>> Entries;
};

/// The mesh's edges, each once (a < b), in a fixed order; `boundary` flags those of one quad only.
std::vector<std::pair<int, int>> UniqueEdges(
  const std::vector<std::array<int, 4>>& quads, std::vector<char>& boundary)
{
  std::vector<std::pair<int, int>> all;
  all.reserve(4 * quads.size());
  for (const auto& q : quads)
  {
    for (int k = 0; k < 4; ++k)
    {
      const int a = q[k], b = q[(k + 1) % 4];
      all.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(all.begin(), all.end());
  std::vector<std::pair<int, int>> edges;
  edges.reserve(all.size() / 2 + 16);
  boundary.clear();
  for (size_t i = 0; i < all.size();)
  {
    size_t j = i + 1;
    while (j < all.size() && all[j] == all[i])
    {
      ++j;
    }
    edges.push_back(all[i]);
    boundary.push_back(j - i == 1 ? 1 : 0);
    i = j;
  }
  return edges;
}
}

std::string GlobalAlignmentReport::ToJson() const
{
  return "{\"Enabled\": " + std::string(this->Enabled ? "true" : "false") +
    ", \"FreeNodes\": " + std::to_string(this->FreeNodes) +
    ", \"MaxNodes\": " + std::to_string(this->MaxNodes) +
    ", \"Skipped\": " + std::string(this->Skipped ? "true" : "false") +
    ", \"Windowed\": " + std::string(this->Windowed ? "true" : "false") +
    ", \"WindowNodes\": " + std::to_string(this->WindowNodes) +
    ", \"RoundKept\": " + std::to_string(this->Round) +
    ", \"PolishRound\": " + std::to_string(this->PolishRound) +
    ", \"PolishKept\": " + std::string(this->PolishKept ? "true" : "false") + "}";
}

int AlignGlobally(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric,
  const std::vector<char>& movable, const GlobalAlignmentOptions& options,
  const GlobalSliding* sliding, GlobalAlignmentReport* report)
{
  size_t free = 0;
  auto done = [&](int round)
  {
    if (report)
    {
      report->Enabled = options.Enabled;
      report->FreeNodes = free;
      report->MaxNodes = options.MaxNodes;
      report->Skipped = options.Enabled && free > options.MaxNodes;
      report->Round = round;
    }
    return round;
  };
  if (!options.Enabled || mesh.Quads.empty())
  {
    return done(0);
  }
  const size_t np = mesh.Points.size();
  auto slides = [&](size_t v)
  { return sliding && (sliding->Tangent[v].x != 0.0 || sliding->Tangent[v].y != 0.0); };
  // Nodes held where they start: those neither movable nor sliding, and the nodes of quads that
  // stay poor with their edges held as hard as MaxStiffness.
  std::vector<char> held(np);
  for (size_t v = 0; v < np; ++v)
  {
    held[v] = !movable[v] && !slides(v);
    free += held[v] ? 0 : 1;
  }
  if (free == 0 || free > options.MaxNodes)
  {
    return done(0);
  }
  std::vector<int> unknown(np, -1);
  const std::vector<Vec2> start = mesh.Points;

  // The edges, linearised where the nodes start. Only the edges and quads with a node not held can
  // change (on a window of a large mesh, a small part of it; SmoothQuads): the rounds visit those
  // alone, and measure the metric at those quads' nodes alone.
  std::vector<char> onBoundary;
  const auto pairs = UniqueEdges(mesh.Quads, onBoundary);
  // Where the edge (a, b) is among them.
  auto pairIndex = [&](int a, int b)
  {
    const std::pair<int, int> key(std::min(a, b), std::max(a, b));
    return static_cast<size_t>(std::lower_bound(pairs.begin(), pairs.end(), key) - pairs.begin());
  };
  // The quads with a node not held, their nodes and their edges (every edge with a node not
  // held, and a few between held nodes, which the rounds hold harder with a poor quad's).
  const int nq = static_cast<int>(mesh.Quads.size());
  std::vector<int> active, activeQuads, logNodes;
  {
    std::vector<char> measured(np, 0), visited(pairs.size(), 0);
    for (int q = 0; q < nq; ++q)
    {
      const auto& ids = mesh.Quads[q];
      if (held[ids[0]] && held[ids[1]] && held[ids[2]] && held[ids[3]])
      {
        continue;
      }
      activeQuads.push_back(q);
      for (int k = 0; k < 4; ++k)
      {
        const int v = ids[k];
        if (!measured[v])
        {
          measured[v] = 1;
          logNodes.push_back(v);
        }
        visited[pairIndex(v, ids[(k + 1) % 4])] = 1;
      }
    }
    for (size_t i = 0; i < pairs.size(); ++i)
    {
      if (visited[i])
      {
        active.push_back(static_cast<int>(i));
      }
    }
  }
  // Those edges alone, and where each is among them (-1: none).
  std::vector<Edge> edges(active.size());
  std::vector<int> slot(pairs.size(), -1);
  for (size_t j = 0; j < active.size(); ++j)
  {
    slot[active[j]] = static_cast<int>(j);
  }
  vtkSMPTools::For(0, static_cast<vtkIdType>(active.size()),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType j = b; j < e; ++j)
      {
        const int i = active[j];
        Edge& edge = edges[j];
        edge.A = pairs[i].first;
        edge.B = pairs[i].second;
        edge.Start = start[edge.B] - start[edge.A];
        edge.F = Decompose(metric(0.5 * (start[edge.A] + start[edge.B])));
        edge.Stiff = 0.0;
        edge.LengthWeight = options.LengthWeight;
        edge.LengthTarget = 1.0;
        edge.AlignmentScale = 1.0;
        const double length = Norm(edge.Start);
        const double ml = MetricLength(edge, edge.Start);
        edge.InBand = ml >= BandLow && ml <= BandHigh;
        if (edge.F.Isotropic() || length == 0.0)
        {
          // No axes to align with: held to its vector (the cross field's lattice stays).
          edge.Along = Vec2{ 0.0, 0.0 };
          edge.Size = 0.0;
          edge.Across = Vec2{ 0.0, 0.0 };
          edge.Stiff = 1.0;
          continue;
        }
        if (onBoundary[i])
        {
          // Along the boundary, whatever the axes: only its metric length (along itself) counts.
          edge.Along = (1.0 / length) * edge.Start;
          edge.Size = length / ml; // its unit metric length
          edge.Across = Vec2{ 0.0, 0.0 };
          continue;
        }
        const double c1 = Dot(edge.Start, edge.F.e1), c2 = Dot(edge.Start, edge.F.e2);
        const bool first = std::fabs(c1) >= std::fabs(c2);
        const Vec2 axis = first ? edge.F.e1 : edge.F.e2;
        const double sign = (first ? c1 : c2) >= 0.0 ? 1.0 : -1.0;
        edge.Along = sign * axis;
        edge.Size = first ? edge.F.h1 : edge.F.h2;
        edge.Across = (1.0 / length) * (first ? edge.F.e2 : edge.F.e1);
      }
    });
  // The nodes' own frames, for the anchor.
  std::vector<Frame> nodeFrames(np);
  vtkSMPTools::For(0, static_cast<vtkIdType>(np),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType v = b; v < e; ++v)
      {
        if (!held[v])
        {
          nodeFrames[v] = Decompose(metric(start[v]));
        }
      }
    });
  // A quad's quality: its metric scaled Jacobian with the metric at its centroid, as the smoothing
  // measures it, or, if lower, as the quality measure does, with the mean of its nodes' metrics
  // (log-Euclidean, aqmMeshQuality.h; they differ where the metric changes within a quad: a
  // corner quad of fig11 at sizes x0.5, seed 10, went from 0.55 to 0.35 by that measure while
  // the first stayed above its floor); `logs` holds log M at the nodes of x.
  std::vector<Metric> logs(np);
  auto nodeLogs = [&](const std::vector<Vec2>& x)
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(logNodes.size()),
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          logs[logNodes[i]] = Log(metric(x[logNodes[i]]));
        }
      });
  };
  auto quality = [&](const std::vector<Vec2>& x, int q)
  {
    const auto& ids = mesh.Quads[q];
    const std::array<Vec2, 4> c{ { x[ids[0]], x[ids[1]], x[ids[2]], x[ids[3]] } };
    const double atCentroid = MetricScaledJacobian(c, metric(0.25 * (c[0] + c[1] + c[2] + c[3])));
    Metric m;
    const double ofNodes = CellMetricSine(
      c.data(), 4, (logs[ids[0]] + logs[ids[1]] + logs[ids[2]] + logs[ids[3]]) * 0.25, m);
    return std::min(atCentroid, ofNodes);
  };
  // Each quad's floor: the guard, or its quality before if lower (the quads that cannot change
  // are never poor).
  std::vector<double> floor(nq, 0.0);
  nodeLogs(start);
  vtkSMPTools::For(0, static_cast<vtkIdType>(activeQuads.size()),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        floor[activeQuads[i]] = QuadFloor(options.Guard, quality(start, activeQuads[i]));
      }
    });
  // Which edge each quad side is.
  auto edgeIndex = [&](int a, int b) { return static_cast<size_t>(slot[pairIndex(a, b)]); };

  // One round: the system of the edges' current weights, solved for the nodes not held (the
  // matrix's pattern, and so the factorisation's ordering, changes only with them).
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  std::vector<char> analysed;
  auto solve =
    [&](const std::vector<Edge>& weights, const std::vector<char>& fixed, std::vector<Vec2>& trial)
  {
    int count = 0;
    for (size_t v = 0; v < np; ++v)
    {
      unknown[v] = fixed[v] ? -1 : count++;
    }
    if (count == 0)
    {
      return false;
    }
    NormalEquations system(unknown, count, start, weights.size() + count);
    for (const Edge& e : weights)
    {
      EdgeRow rows[4];
      int n = 0;
      if (e.Along.x != 0.0 || e.Along.y != 0.0)
      {
        rows[n++] = { (1.0 / e.Size) * e.Along, e.LengthTarget, e.LengthWeight };
      }
      if (e.Across.x != 0.0 || e.Across.y != 0.0)
      {
        rows[n++] = { e.Across, 0.0, options.AlignmentWeight * e.AlignmentScale };
      }
      if (e.Stiff > 0.0)
      {
        // Held to its vector, in the metric's units at its midpoint.
        const Vec2 u1 = (1.0 / e.F.h1) * e.F.e1, u2 = (1.0 / e.F.h2) * e.F.e2;
        rows[n++] = { u1, Dot(u1, e.Start), e.Stiff };
        rows[n++] = { u2, Dot(u2, e.Start), e.Stiff };
      }
      system.AddEdge(e.A, e.B, rows, n);
    }
    for (size_t v = 0; v < np; ++v)
    {
      if (unknown[v] >= 0)
      {
        const Frame& f = nodeFrames[v];
        const Vec2 u1 = (1.0 / f.h1) * f.e1, u2 = (1.0 / f.h2) * f.e2;
        system.AddNodeRow(static_cast<int>(v), u1, Dot(u1, start[v]), options.Anchor);
        system.AddNodeRow(static_cast<int>(v), u2, Dot(u2, start[v]), options.Anchor);
        if (slides(v))
        {
          // Off the boundary's tangent: held (in the metric's units across it).
          const Vec2 t = sliding->Tangent[v];
          const Vec2 n{ -t.y, t.x };
          const double across = Norm(f.ToUnit(n));
          system.AddNodeRow(
            static_cast<int>(v), across * n, across * Dot(n, start[v]), NormalStiffness);
        }
      }
    }
    Eigen::VectorXd x;
    const bool analyse = fixed != analysed;
    analysed = fixed;
    if (!system.Solve(solver, analyse, x))
    {
      return false;
    }
    for (size_t v = 0; v < np; ++v)
    {
      trial[v] = unknown[v] >= 0 ? Vec2{ x[2 * unknown[v]], x[2 * unknown[v] + 1] } : start[v];
    }
    for (size_t v = 0; sliding && v < np; ++v)
    {
      if (unknown[v] >= 0 && slides(v))
      {
        // Back on the boundary, as far along it as the solve moved it along its tangent.
        trial[v] =
          sliding->Place(static_cast<int>(v), Dot(sliding->Tangent[v], trial[v] - start[v]));
      }
    }
    return true;
  };
  // The quads of a trial below their floor, and their count.
  std::vector<char> poor(nq, 0);
  auto findPoor = [&](const std::vector<Vec2>& trial)
  {
    nodeLogs(trial);
    vtkSMPTools::For(0, static_cast<vtkIdType>(activeQuads.size()),
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          poor[activeQuads[i]] = quality(trial, activeQuads[i]) < floor[activeQuads[i]];
        }
      });
    return static_cast<int>(std::count(poor.begin(), poor.end(), 1));
  };
  // Whether an edge that starts in the band left it in a trial, and how many did (the rule's
  // count).
  auto leaves = [&](const Edge& e, const std::vector<Vec2>& trial)
  {
    const double ml = MetricLength(e, trial[e.B] - trial[e.A]);
    return e.InBand && (ml < std::sqrt(0.5) || ml > std::sqrt(2.0));
  };
  auto leftBand = [&](const std::vector<Vec2>& trial)
  {
    int left = 0;
    for (const Edge& e : edges)
    {
      left += leaves(e, trial);
    }
    return left;
  };
  // The band's repair: the ends of the edges that left it in a trial held where they start.
  auto holdLeaving = [&](const std::vector<Vec2>& trial, std::vector<char>& hold)
  {
    for (const Edge& e : edges)
    {
      if (leaves(e, trial))
      {
        hold[e.A] = hold[e.B] = 1;
      }
    }
  };
  const int maxLeft = static_cast<int>(MaxLeftShare * pairs.size());

  std::vector<Vec2> trial = start;
  // The last trial without a poor quad (kept if the rounds run out with edges still leaving the
  // band or the reweighting unfinished).
  std::vector<Vec2> lastGood;
  int lastGoodRound = 0;
  // Without one, the round with the fewest poor quads within the band's limit (the later on a
  // tie): its weights, with the nodes of its poor quads held, for the repair rounds below.
  std::vector<Edge> repairEdges;
  std::vector<char> repairHeld;
  int fewestPoor = nq + 1, fewestPoorRound = 0;
  // Without either, the round without a poor quad whose edges left the band least: its weights
  // and held nodes, for the band's repair rounds below.
  std::vector<Edge> bandEdges;
  std::vector<char> bandHeld;
  int fewestLeft = static_cast<int>(pairs.size()) + 1, fewestLeftRound = 0;
  for (int round = 1; round <= options.MaxRounds; ++round)
  {
    if (!solve(edges, held, trial))
    {
      return done(0);
    }
    // The quads that fall below their floor; their edges are held harder in the next round.
    const int poorCount = findPoor(trial);
    const int left = leftBand(trial);
    const bool repairable = poorCount > 0 && left <= maxLeft && poorCount <= fewestPoor;
    if (repairable)
    {
      repairHeld = held;
    }
    for (int q = 0; q < nq; ++q)
    {
      if (!poor[q])
      {
        continue;
      }
      const auto& ids = mesh.Quads[q];
      bool hardest = false;
      for (int k = 0; k < 4; ++k)
      {
        Edge& e = edges[edgeIndex(ids[k], ids[(k + 1) % 4])];
        hardest = hardest || e.Stiff >= MaxStiffness;
        e.Stiff = std::min(MaxStiffness, std::max(1.0, 3.0 * e.Stiff));
      }
      for (int k = 0; k < 4; ++k)
      {
        held[ids[k]] = held[ids[k]] || hardest;
        if (repairable)
        {
          repairHeld[ids[k]] = 1;
        }
      }
    }
    // The edges that would leave the band.
    int leaving = 0;
    for (Edge& e : edges)
    {
      const double ml = MetricLength(e, trial[e.B] - trial[e.A]);
      if (e.InBand && (ml < BandLow || ml > BandHigh) && e.LengthWeight < MaxStiffness)
      {
        e.LengthWeight = std::min(MaxStiffness, 3.0 * e.LengthWeight);
        if (e.Size > 0.0) // isotropic edges have no length row
        {
          e.LengthTarget =
            std::clamp(Dot(e.Along, e.Start) / e.Size, HeldLengthLow, 1.0 / HeldLengthLow);
        }
        ++leaving;
      }
    }
    // Robust reweighting of the angles (the scale multiplies the row, so its square weighs).
    if (options.Reweighting == GlobalAlignmentOptions::Robust::Cauchy && options.CauchyScale > 0.0)
    {
      for (Edge& e : edges)
      {
        const double t = Dot(e.Across, trial[e.B] - trial[e.A]) / options.CauchyScale;
        e.AlignmentScale = 1.0 / std::sqrt(1.0 + t * t);
      }
    }
    else if (options.Reweighting == GlobalAlignmentOptions::Robust::Linear &&
      options.RobustSlope > 0.0)
    {
      for (Edge& e : edges)
      {
        const double r = std::fabs(Dot(e.Across, trial[e.B] - trial[e.A]));
        e.AlignmentScale = r > options.RobustSlope ? std::sqrt(options.RobustSlope / r) : 1.0;
      }
    }
    if (poorCount == 0 && left <= maxLeft)
    {
      lastGood = trial;
      lastGoodRound = round;
    }
    if (repairable)
    {
      repairEdges = edges;
      fewestPoor = poorCount;
      fewestPoorRound = round;
    }
    if (options.RepairBand && poorCount == 0 && left > maxLeft && left < fewestLeft)
    {
      // The next round's weights, with the ends of this round's edges out of the band held
      // (the earlier round on a tie).
      bandEdges = edges;
      bandHeld = held;
      holdLeaving(trial, bandHeld);
      fewestLeft = left;
      fewestLeftRound = round;
    }
    if (poorCount == 0 && leaving == 0 && round >= options.MinRounds)
    {
      break;
    }
  }
  // No round without a poor quad: from the one with the fewest, rounds that hold the nodes of
  // the quads still poor where they start (the others adapt to them), until none is.
  for (int repair = 1; lastGoodRound == 0 && fewestPoorRound > 0 && repair <= RepairRounds;
       ++repair)
  {
    if (!solve(repairEdges, repairHeld, trial))
    {
      return done(0);
    }
    const int poorCount = findPoor(trial);
    const int left = leftBand(trial);
    if (left > maxLeft)
    {
      break;
    }
    if (poorCount == 0)
    {
      lastGood = trial;
      lastGoodRound = fewestPoorRound;
    }
    for (int q = 0; q < nq; ++q)
    {
      for (int k = 0; poor[q] && k < 4; ++k)
      {
        repairHeld[mesh.Quads[q][k]] = 1;
      }
    }
  }
  // Still none, but rounds without a poor quad: from the one whose edges left the band least,
  // rounds that hold the ends of the edges that leave it where they start (those of that round
  // first, then those of each repair round), until few enough do.
  for (int repair = 1; lastGoodRound == 0 && fewestLeftRound > 0 && repair <= RepairRounds;
       ++repair)
  {
    if (!solve(bandEdges, bandHeld, trial))
    {
      return done(0);
    }
    if (findPoor(trial) > 0)
    {
      break;
    }
    if (leftBand(trial) <= maxLeft)
    {
      lastGood = trial;
      lastGoodRound = fewestLeftRound;
      break;
    }
    holdLeaving(trial, bandHeld);
  }
  if (lastGoodRound > 0)
  {
    mesh.Points = lastGood;
  }
  return done(lastGoodRound);
}

bool PolishAlignment(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric,
  const std::vector<char>& movable, const GlobalAlignmentOptions& options,
  GlobalAlignmentReport* report)
{
  auto done = [&](int round, bool kept)
  {
    if (report)
    {
      report->PolishRound = round;
      report->PolishKept = kept;
    }
    return kept;
  };
  const size_t free = static_cast<size_t>(std::count(movable.begin(), movable.end(), 1));
  if (!options.Enabled || !options.Polish || mesh.Quads.empty() || !mesh.Triangles.empty() ||
    free == 0 || free > options.MaxNodes)
  {
    return done(0, false);
  }
  std::vector<Metric> metrics(mesh.Points.size());
  auto measure = [&]()
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(metrics.size()),
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType v = b; v < e; ++v)
        {
          metrics[v] = metric(mesh.Points[v]);
        }
      });
    return ComputeMeshQuality(mesh, metrics);
  };
  const MeshQuality before = measure();
  if (before.AlignmentP90 <= options.PolishFrom)
  {
    return done(0, false);
  }
  GlobalAlignmentOptions square = options;
  square.Reweighting = GlobalAlignmentOptions::Robust::Linear;
  square.RobustSlope = 0.0;
  square.AlignmentWeight = options.PolishWeight;
  // Without reweighting, a round with no guard to tighten solves the same system again.
  square.MinRounds = 1;
  // The worst quad stays the worst it was (to the guard's slack), and none falls below the guard.
  square.Guard = std::max(options.Guard, before.MetricJacobianMin);
  const std::vector<Vec2> start = mesh.Points;
  const int round = AlignGlobally(mesh, metric, movable, square);
  if (round == 0)
  {
    return done(0, false);
  }
  const MeshQuality after = measure();
  const bool kept = after.AlignmentP90 < before.AlignmentP90 &&
    after.EdgesOff10Degrees < before.EdgesOff10Degrees &&
    after.AlignmentMedian <= std::max(options.PolishMedian, before.AlignmentMedian) &&
    after.MetricJacobianMin >= QuadFloor(options.Guard, before.MetricJacobianMin);
  if (!kept)
  {
    mesh.Points = start;
  }
  return done(round, kept);
}
}
