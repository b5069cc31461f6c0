#include "aqmDefectRepair.h"

#include "aqmAlignmentSolve.h"
#include "aqmMeshQuality.h"
#include "aqmTriangulation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <map>
#include <thread>
#include <unordered_map>

namespace aqm
{
namespace
{
struct Cell
{
  std::array<int, 4> V;
  int N; ///< 3 or 4 corners
};

double CellArea(const std::vector<Vec2>& p, const int* v, int n)
{
  double a = 0.0;
  for (int j = 0; j < n; ++j)
  {
    a += Cross(p[v[j]], p[v[(j + 1) % n]]);
  }
  return 0.5 * a;
}

/// The cells as a mixed mesh over `points`.
MixedMesh ToMixed(const std::vector<Vec2>& points, const std::vector<Cell>& cells)
{
  MixedMesh m;
  m.Points = points;
  for (const Cell& c : cells)
  {
    if (c.N == 4)
    {
      m.Quads.push_back({ { c.V[0], c.V[1], c.V[2], c.V[3] } });
    }
    else
    {
      m.Triangles.push_back({ { c.V[0], c.V[1], c.V[2] } });
    }
  }
  return m;
}

/// The angle of d to the nearer principal axis of m, in degrees (AngleToAxes); negative where m
/// has no axes.
double AxisAngle(const Metric& m, Vec2 d)
{
  const Frame f = Decompose(m);
  return f.Isotropic() ? -1.0 : AngleToAxes(d, f);
}

/// What the acceptance of an edit looks at, over a patch's elements.
struct PatchMeasures
{
  int Triangles = 0;
  double MinScore = 1.0;
  int BadEdges = 0;
  double AngleSum = 0.0; ///< degrees off the nearer axis, summed over the edges
  double Area = 0.0;
  double Elements = 0.0;    ///< quads, and triangles as 3/4 (the split makes 4 and 3 quads)
  double MetricCells = 0.0; ///< the patch's area in cells (the metric's at each centroid, M / 4)
};

/// A patch: elements around a defect, their nodes (local numbering) and the boundary edges that
/// stay.
struct Patch
{
  std::vector<int> Cells;
  std::vector<int> Nodes;  ///< local to global
  std::vector<int> Inside; ///< per local node: its elements in the patch
  std::vector<std::array<int, 2>> Segments;
};

/// How well a patch can align: its elements split (step 7, chord midpoints) and the split's inner
/// nodes moved by the global alignment solve with the patch's boundary held; the edges then more
/// than 10 degrees off the metric's axes.
int AlignedMisfit(const std::vector<Vec2>& points, const std::vector<Cell>& cells,
  const std::function<Metric(Vec2)>& metric)
{
  MixedMesh fine = SplitToQuads(ToMixed(points, cells), {});
  std::map<std::pair<int, int>, int> edges;
  for (const auto& q : fine.Quads)
  {
    for (int j = 0; j < 4; ++j)
    {
      ++edges[{ std::min(q[j], q[(j + 1) % 4]), std::max(q[j], q[(j + 1) % 4]) }];
    }
  }
  std::vector<char> movable(fine.Points.size(), 1);
  for (const auto& [e, n] : edges)
  {
    if (n == 1)
    {
      movable[e.first] = movable[e.second] = 0;
    }
  }
  AlignGlobally(fine, metric, movable);
  int off = 0;
  for (const auto& [e, n] : edges)
  {
    const Vec2 a = fine.Points[e.first], b = fine.Points[e.second];
    off += AxisAngle(metric(0.5 * (a + b)), b - a) > 10.0 ? 1 : 0;
  }
  return off;
}

/// The metric's values remembered by point, for the repair's own sequential calls (the patches'
/// triangulations, merges and measures evaluate it again and again at the same midpoints and
/// centroids: each candidate's edits share most of their nodes). Calls from another thread than
/// the one that made it go to the metric itself (AlignGlobally runs on vtkSMPTools threads), so
/// the table is never written by two threads.
class MetricMemo
{
public:
  explicit MetricMemo(const std::function<Metric(Vec2)>& metric)
    : Evaluate(metric)
    , Owner(std::this_thread::get_id())
  {
  }

  Metric operator()(Vec2 p) const
  {
    if (std::this_thread::get_id() != this->Owner)
    {
      return this->Evaluate(p);
    }
    std::pair<std::uint64_t, std::uint64_t> key;
    std::memcpy(&key.first, &p.x, sizeof(double));
    std::memcpy(&key.second, &p.y, sizeof(double));
    const auto found = this->Values.find(key);
    if (found != this->Values.end())
    {
      return found->second;
    }
    const Metric m = this->Evaluate(p);
    this->Values.emplace(key, m);
    return m;
  }

  void Clear() { this->Values.clear(); }

private:
  struct Hash
  {
    size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& k) const
    {
      return std::hash<std::uint64_t>()(k.first * 0x9E3779B97F4A7C15ull ^ k.second);
    }
  };
  const std::function<Metric(Vec2)>& Evaluate;
  const std::thread::id Owner;
  mutable std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, Metric, Hash> Values;
};

class Repairer
{
public:
  Repairer(MixedMesh& mesh, int fixed, const std::function<Metric(Vec2)>& metric,
    const DefectRepairOptions& options,
    const std::map<std::pair<int, int>, Vec2>& boundaryMidpoints, const std::vector<char>& corners)
    : Mesh(mesh)
    , Fixed(fixed)
    , Memo(metric)
    , MetricAt([this](Vec2 p) { return this->Memo(p); })
    , RawMetric(metric)
    , Options(options)
    , BoundaryMidpoints(boundaryMidpoints)
    , Corners(corners)
    , P(mesh.Points)
    , Dead(mesh.Points.size(), 0)
    , NodeCells(mesh.Points.size())
  {
    for (const auto& q : mesh.Quads)
    {
      this->AddCell({ { q[0], q[1], q[2], q[3] }, 4 });
    }
    for (const auto& t : mesh.Triangles)
    {
      this->AddCell({ { t[0], t[1], t[2], -1 }, 3 });
    }
  }

  // MetricAt calls this object's memo: a copy would call the original's.
  Repairer(const Repairer&) = delete;
  Repairer& operator=(const Repairer&) = delete;

  DefectRepairReport Run()
  {
    DefectRepairReport report;
    report.Before = this->Defects();
    const size_t free = this->P.size() -
      static_cast<size_t>(std::min<int>(this->Fixed, static_cast<int>(this->P.size())));
    if (free > this->Options.MaxNodes)
    {
      report.Skipped = true;
      report.After = report.Before;
      return report;
    }
    PatchMeasures all;
    for (const Cell& c : this->Cells) // none deleted yet
    {
      this->AddCellArea(this->P, c, all);
    }
    this->Elements = all.Elements;
    this->MetricCells = all.MetricCells;
    this->StartDensity = all.MetricCells > 0.0 ? all.Elements / all.MetricCells : 1.0;
    this->Dirty.assign(this->P.size(), 1);
    for (int sweep = 0; sweep < this->Options.Sweeps; ++sweep)
    {
      this->NextDirty.assign(this->P.size(), 0);
      int edits = 0;
      for (const int v : this->NodeCandidates())
      {
        if (this->Dirty[v] && this->IsNodeCandidate(v))
        {
          edits += this->TryNode(v, report) ? 1 : 0;
        }
      }
      this->Dirty.swap(this->NextDirty);
      if (edits == 0)
      {
        break;
      }
    }
    report.After = this->Defects();
    this->Write();
    return report;
  }

private:
  MixedMesh& Mesh;
  const int Fixed;
  MetricMemo Memo;
  /// The metric through the memo, and the metric itself (for the alignment check's parallel solve).
  const std::function<Metric(Vec2)> MetricAt;
  const std::function<Metric(Vec2)>& RawMetric;
  const DefectRepairOptions& Options;
  const std::map<std::pair<int, int>, Vec2>& BoundaryMidpoints;
  const std::vector<char>& Corners;
  std::vector<Vec2> P;
  std::vector<char> Dead;
  std::vector<Cell> Cells;
  std::vector<char> CellDead;
  std::vector<std::vector<int>> NodeCells;
  std::vector<int> Stamp;             ///< per cell: the patch that last took it
  std::vector<char> Dirty, NextDirty; ///< per node: a candidate in this sweep, in the next
  std::vector<int> LastPatchNodes;
  int CurrentStamp = 0;
  double Elements = 0.0, MetricCells = 0.0, StartDensity = 1.0; ///< the whole mesh's

  /// An edit that takes elements off may not take the mesh's elements below DensityFloor of its
  /// area in cells, nor below where they started if that is lower.
  bool KeepsDensity(const PatchMeasures& before, const PatchMeasures& after) const
  {
    if (after.Elements >= before.Elements)
    {
      return true;
    }
    const double elements = this->Elements + after.Elements - before.Elements;
    const double cells = this->MetricCells + after.MetricCells - before.MetricCells;
    return elements >= std::min(this->StartDensity, this->Options.DensityFloor) * cells;
  }

  void AddCell(const Cell& c)
  {
    const int id = static_cast<int>(this->Cells.size());
    this->Cells.push_back(c);
    this->CellDead.push_back(0);
    this->Stamp.push_back(0);
    for (int j = 0; j < c.N; ++j)
    {
      this->NodeCells[c.V[j]].push_back(id);
    }
  }

  void RemoveCell(int id)
  {
    this->CellDead[id] = 1;
    const Cell& c = this->Cells[id];
    for (int j = 0; j < c.N; ++j)
    {
      auto& list = this->NodeCells[c.V[j]];
      list.erase(std::find(list.begin(), list.end(), id));
    }
  }

  bool Free(int v) const { return v >= this->Fixed; }
  /// An irregular vertex of the all-quad mesh: a free node in other than four elements.
  bool Irregular(int v, size_t cells) const { return this->Free(v) && cells != 4 && cells > 0; }

  int Defects() const
  {
    int n = 0;
    for (size_t c = 0; c < this->Cells.size(); ++c)
    {
      n += (!this->CellDead[c] && this->Cells[c].N == 3) ? 1 : 0;
    }
    for (size_t v = 0; v < this->P.size(); ++v)
    {
      n +=
        (!this->Dead[v] && this->Irregular(static_cast<int>(v), this->NodeCells[v].size())) ? 1 : 0;
    }
    return n;
  }

  bool InTriangle(int v) const
  {
    for (const int c : this->NodeCells[v])
    {
      if (this->Cells[c].N == 3)
      {
        return true;
      }
    }
    return false;
  }

  bool IsNodeCandidate(int v) const
  {
    return !this->Dead[v] && this->Free(v) && !this->NodeCells[v].empty() &&
      (this->NodeCells[v].size() != 4 || this->InTriangle(v)) && !this->NextToCorner(v);
  }

  /// In an element with a sharp corner of the domain (see RepairLatticeDefects).
  bool NextToCorner(int v) const
  {
    for (const int c : this->NodeCells[v])
    {
      if (this->AtCorner(c))
      {
        return true;
      }
    }
    return false;
  }

  /// An element with a sharp corner of the domain: no patch reaches it.
  bool AtCorner(int c) const
  {
    const Cell& cell = this->Cells[c];
    for (int j = 0; j < cell.N; ++j)
    {
      const size_t u = static_cast<size_t>(cell.V[j]);
      if (u < this->Corners.size() && this->Corners[u])
      {
        return true;
      }
    }
    return false;
  }

  std::vector<int> NodeCandidates() const
  {
    std::vector<int> out;
    for (size_t v = 0; v < this->P.size(); ++v)
    {
      if (this->IsNodeCandidate(static_cast<int>(v)))
      {
        out.push_back(static_cast<int>(v));
      }
    }
    return out;
  }

  /// The elements within Rings rings of the seeds' elements; false when the patch's boundary is
  /// not made of simple loops (elements that touch at a node only).
  bool Gather(const std::vector<int>& seeds, Patch& patch, int rings = -1)
  {
    rings = rings < 0 ? this->Options.Rings : rings;
    ++this->CurrentStamp;
    patch = Patch();
    for (const int s : seeds)
    {
      for (const int c : this->NodeCells[s])
      {
        if (this->Stamp[c] != this->CurrentStamp)
        {
          this->Stamp[c] = this->CurrentStamp;
          patch.Cells.push_back(c);
        }
      }
    }
    bool corner = false;
    size_t begin = 0;
    for (int ring = 0; ring < rings; ++ring)
    {
      const size_t end = patch.Cells.size();
      for (size_t i = begin; i < end; ++i)
      {
        const Cell& cell = this->Cells[patch.Cells[i]];
        for (int j = 0; j < cell.N; ++j)
        {
          for (const int c : this->NodeCells[cell.V[j]])
          {
            if (this->Stamp[c] != this->CurrentStamp)
            {
              this->Stamp[c] = this->CurrentStamp;
              patch.Cells.push_back(c);
              corner = corner || this->AtCorner(c);
            }
          }
        }
      }
      begin = end;
    }
    std::sort(patch.Cells.begin(), patch.Cells.end());
    if (corner)
    {
      return false; // a patch that reaches a sharp corner is not meshed again
    }
    std::map<int, int> local;
    std::map<std::pair<int, int>, int> directed;
    for (const int c : patch.Cells)
    {
      const Cell& cell = this->Cells[c];
      for (int j = 0; j < cell.N; ++j)
      {
        const int a = cell.V[j], b = cell.V[(j + 1) % cell.N];
        if (local.emplace(a, static_cast<int>(patch.Nodes.size())).second)
        {
          patch.Nodes.push_back(a);
          patch.Inside.push_back(0);
        }
        ++patch.Inside[local[a]];
        directed[{ a, b }] = 1;
      }
    }
    std::vector<int> out(patch.Nodes.size(), 0);
    for (const auto& [e, one] : directed)
    {
      if (!directed.count({ e.second, e.first }))
      {
        const int a = local[e.first];
        if (++out[a] > 1)
        {
          return false;
        }
        patch.Segments.push_back({ { a, local[e.second] } });
      }
    }
    return true;
  }

  /// A cell's area, its area in cells and its count as elements of the split, added to m.
  void AddCellArea(const std::vector<Vec2>& p, const Cell& c, PatchMeasures& m) const
  {
    const double area = CellArea(p, c.V.data(), c.N);
    m.Area += area;
    Vec2 centroid{ 0.0, 0.0 };
    for (int j = 0; j < c.N; ++j)
    {
      centroid = centroid + p[c.V[j]];
    }
    const Metric M = this->MetricAt((1.0 / c.N) * centroid) * 0.25;
    m.MetricCells += std::fabs(area) * std::sqrt(std::max(0.0, M.Det()));
    m.Elements += c.N == 4 ? 1.0 : 0.75;
  }

  PatchMeasures Measure(const std::vector<Vec2>& p, const std::vector<Cell>& cells) const
  {
    PatchMeasures m;
    std::map<std::pair<int, int>, int> edges;
    for (const Cell& c : cells)
    {
      this->AddCellArea(p, c, m);
      if (c.N == 3)
      {
        ++m.Triangles;
      }
      else
      {
        const double score =
          MetricScore({ { p[c.V[0]], p[c.V[1]], p[c.V[2]], p[c.V[3]] } }, this->MetricAt);
        m.MinScore = std::min(m.MinScore, score);
      }
      for (int j = 0; j < c.N; ++j)
      {
        const int a = c.V[j], b = c.V[(j + 1) % c.N];
        edges[{ std::min(a, b), std::max(a, b) }] = 1;
      }
    }
    for (const auto& [e, one] : edges)
    {
      const Vec2 a = p[e.first], b = p[e.second], d = b - a;
      const Metric M = this->MetricAt(0.5 * (a + b));
      const double length = 0.5 * M.Length(d); // in cells: the packing's metric is M / 4
      m.BadEdges += (length < this->Options.ShortEdge || length > this->Options.LongEdge) ? 1 : 0;
      m.AngleSum += std::max(0.0, AxisAngle(M, d));
    }
    return m;
  }

  /// An edit of a patch: its nodes' positions (local numbering; a deleted node is left out, an
  /// added one is last) and what each is globally (-1: added).
  struct Edit
  {
    std::vector<Vec2> Points;
    std::vector<int> Global;
    std::vector<int> Outside; ///< elements outside the patch, per node
    std::vector<std::array<int, 2>> Segments;
    int Kind = 0; ///< 0 delete, 1 move
  };

  struct Remeshed
  {
    std::vector<Cell> Cells; ///< local numbering of the edit
    int Defects = 0;
    PatchMeasures Measures;
    int Edit = -1;
  };

  /// Steps 5 and 6 on the edit's patch; false when they fail or do not cover it.
  bool Remesh(const Edit& edit, double area, Remeshed& out) const
  {
    MixedMesh m;
    try
    {
      Triangulation triangulation(edit.Points, edit.Segments);
      triangulation.FlipToMetricDelaunay(this->MetricAt);
      m =
        MergeTriangles(edit.Points, triangulation.Triangles(), this->MetricAt, this->Options.Score,
          this->Options.AugmentDepth, this->Options.AugmentTriangleCost, this->Options.ValenceCost);
      if (this->Options.Recut)
      {
        RecutLeftoverTriangles(m, this->MetricAt);
      }
    }
    catch (const std::exception&)
    {
      return false;
    }
    out.Cells.clear();
    std::vector<int> inside(edit.Points.size(), 0);
    for (const auto& q : m.Quads)
    {
      out.Cells.push_back({ { q[0], q[1], q[2], q[3] }, 4 });
    }
    for (const auto& t : m.Triangles)
    {
      out.Cells.push_back({ { t[0], t[1], t[2], -1 }, 3 });
    }
    for (const Cell& c : out.Cells)
    {
      for (int j = 0; j < c.N; ++j)
      {
        ++inside[c.V[j]];
      }
    }
    out.Measures = this->Measure(edit.Points, out.Cells);
    if (std::fabs(out.Measures.Area - area) > 1e-9 * std::fabs(area))
    {
      return false;
    }
    out.Defects = out.Measures.Triangles;
    for (size_t u = 0; u < edit.Points.size(); ++u)
    {
      if (inside[u] == 0)
      {
        return false; // a node left out (moved out of the patch)
      }
      const int g = edit.Global[u];
      const bool free = g < 0 || this->Free(g);
      out.Defects += (free && edit.Outside[u] + inside[u] != 4) ? 1 : 0;
    }
    return true;
  }

  /// The edit's inner nodes (free, in no element outside the patch) relaxed towards the lattice
  /// the metric asks for (DefectRepairOptions::RelaxSweeps): Gauss-Seidel sweeps, each node moved
  /// towards the mean of its neighbours along the quads' sides (and the triangles' sides within 30
  /// degrees of an axis), each offset by one cell along the metric's axis nearer that side. A
  /// side's frame is the metric's at its midpoint before the sweeps.
  Edit Relax(const Edit& edit, const std::vector<Cell>& cells) const
  {
    Edit out = edit;
    const size_t n = edit.Points.size();
    std::vector<char> movable(n, 0);
    for (size_t u = 0; u < n; ++u)
    {
      const int g = edit.Global[u];
      movable[u] = edit.Outside[u] == 0 && (g < 0 || this->Free(g));
    }
    std::map<std::pair<int, int>, char> sides; // in a quad
    for (const Cell& c : cells)
    {
      for (int j = 0; j < c.N; ++j)
      {
        const int a = c.V[j], b = c.V[(j + 1) % c.N];
        sides[{ std::min(a, b), std::max(a, b) }] |= c.N == 4 ? 1 : 0;
      }
    }
    const double tan30 = std::tan(M_PI / 6.0);
    std::vector<std::vector<std::pair<int, Frame>>> around(n);
    for (const auto& [e, inQuad] : sides)
    {
      if (!movable[e.first] && !movable[e.second])
      {
        continue;
      }
      const Vec2 a = out.Points[e.first], b = out.Points[e.second];
      const Frame f = Decompose(this->MetricAt(0.5 * (a + b)) * 0.25);
      const Vec2 u = f.ToUnit(b - a);
      if (!inQuad &&
        std::min(std::fabs(u.x), std::fabs(u.y)) > tan30 * std::max(std::fabs(u.x), std::fabs(u.y)))
      {
        continue;
      }
      around[e.first].push_back({ e.second, f });
      around[e.second].push_back({ e.first, f });
    }
    for (int sweep = 0; sweep < this->Options.RelaxSweeps; ++sweep)
    {
      for (size_t v = 0; v < n; ++v)
      {
        if (!movable[v] || around[v].empty())
        {
          continue;
        }
        Vec2 sum{ 0.0, 0.0 };
        for (const auto& [w, f] : around[v])
        {
          // One cell from w, along the axis nearer the side (any way where the metric has none).
          const Vec2 u = f.ToUnit(out.Points[v] - out.Points[w]);
          Vec2 cell = u;
          if (!f.Isotropic())
          {
            cell = std::fabs(u.x) >= std::fabs(u.y) ? Vec2{ u.x >= 0 ? 1.0 : -1.0, 0.0 }
                                                    : Vec2{ 0.0, u.y >= 0 ? 1.0 : -1.0 };
          }
          else if (const double length = std::hypot(u.x, u.y); length > 0.0)
          {
            cell = (1.0 / length) * u;
          }
          sum = sum + (out.Points[w] + f.FromUnit(cell));
        }
        const Vec2 target = (1.0 / static_cast<double>(around[v].size())) * sum;
        out.Points[v] = out.Points[v] + this->Options.RelaxWeight * (target - out.Points[v]);
      }
    }
    return out;
  }

  /// Tries the edits and keeps the best; true when one is kept.
  /// The elements of the check region (the patch's seeds' rings, wider than the patch) outside
  /// the patch, in the numbering of `points` (nodes not there yet appended, globally numbered by
  /// `global`).
  std::vector<Cell> Surround(
    const std::vector<int>& outer, std::vector<Vec2>& points, std::vector<int> global) const
  {
    std::map<int, int> local;
    for (size_t u = 0; u < global.size(); ++u)
    {
      if (global[u] >= 0)
      {
        local[global[u]] = static_cast<int>(u);
      }
    }
    std::vector<Cell> out;
    for (const int c : outer)
    {
      Cell cell = this->Cells[c];
      for (int j = 0; j < cell.N; ++j)
      {
        auto it = local.find(cell.V[j]);
        if (it == local.end())
        {
          it = local.emplace(cell.V[j], static_cast<int>(points.size())).first;
          points.push_back(this->P[cell.V[j]]);
        }
        cell.V[j] = it->second;
      }
      out.push_back(cell);
    }
    return out;
  }

  /// Quads of the split of a patch's elements (step 7, with the boundary's midpoints on the input
  /// boundary) that are not strictly convex: at a curved wall, a node moved or deleted next to it
  /// can leave a cell too thin for its boundary side's bulge.
  int SplitFolds(const std::vector<Vec2>& points, const std::vector<Cell>& cells,
    const std::vector<int>& global) const
  {
    bool boundary = false;
    for (const Cell& c : cells)
    {
      for (int j = 0; j < c.N; ++j)
      {
        boundary = boundary || (global[c.V[j]] >= 0 && !this->Free(global[c.V[j]]));
      }
    }
    if (!boundary)
    {
      return 0;
    }
    std::map<std::pair<int, int>, Vec2> midpoints;
    for (const Cell& c : cells)
    {
      for (int j = 0; j < c.N; ++j)
      {
        const int a = c.V[j], b = c.V[(j + 1) % c.N];
        const int ga = global[a], gb = global[b];
        if (ga < 0 || gb < 0)
        {
          continue;
        }
        const auto it = this->BoundaryMidpoints.find({ std::min(ga, gb), std::max(ga, gb) });
        if (it != this->BoundaryMidpoints.end())
        {
          midpoints[{ std::min(a, b), std::max(a, b) }] = it->second;
        }
      }
    }
    const MixedMesh fine = SplitToQuads(ToMixed(points, cells), midpoints);
    int folds = 0;
    for (const auto& q : fine.Quads)
    {
      for (int j = 0; j < 4; ++j)
      {
        const Vec2 a = fine.Points[q[j]], b = fine.Points[q[(j + 1) % 4]],
                   c = fine.Points[q[(j + 2) % 4]];
        if (Cross(b - a, c - b) <= 0.0)
        {
          ++folds;
          break;
        }
      }
    }
    return folds;
  }

  /// AlignedMisfit of a patch's elements with the check region's elements around them.
  int SurroundedMisfit(const std::vector<Vec2>& points, const std::vector<Cell>& cells,
    const std::vector<int>& global, const std::vector<int>& outer) const
  {
    std::vector<Vec2> p = points;
    std::vector<Cell> all = cells;
    const auto around = this->Surround(outer, p, global);
    all.insert(all.end(), around.begin(), around.end());
    return AlignedMisfit(p, all, this->RawMetric);
  }

  /// The nodes within the check region of an edit are candidates again in the next sweep.
  void MarkChanged(const std::vector<int>& seeds)
  {
    Patch region;
    std::vector<int> alive;
    for (const int v : seeds)
    {
      if (!this->Dead[v])
      {
        alive.push_back(v);
      }
    }
    // A deleted seed: its patch's nodes are what changed, reached from its old neighbours.
    for (const int v : seeds)
    {
      if (this->Dead[v])
      {
        alive.insert(alive.end(), this->LastPatchNodes.begin(), this->LastPatchNodes.end());
      }
    }
    this->Gather(alive, region, this->Options.Rings + std::max(0, this->Options.CheckRings));
    for (const int c : region.Cells)
    {
      const Cell& cell = this->Cells[c];
      for (int j = 0; j < cell.N; ++j)
      {
        this->NextDirty[cell.V[j]] = 1;
      }
    }
  }

  bool TryEdits(const Patch& patch, std::vector<Edit> edits, DefectRepairReport& report,
    const std::vector<int>& seeds)
  {
    std::vector<Cell> old;
    for (const int c : patch.Cells)
    {
      Cell cell = this->Cells[c];
      for (int j = 0; j < cell.N; ++j)
      {
        cell.V[j] = static_cast<int>(
          std::find(patch.Nodes.begin(), patch.Nodes.end(), cell.V[j]) - patch.Nodes.begin());
      }
      old.push_back(cell);
    }
    std::vector<Vec2> oldPoints;
    for (const int g : patch.Nodes)
    {
      oldPoints.push_back(this->P[g]);
    }
    const PatchMeasures before = this->Measure(oldPoints, old);
    int defects = before.Triangles;
    for (size_t u = 0; u < patch.Nodes.size(); ++u)
    {
      defects += this->Irregular(patch.Nodes[u], this->NodeCells[patch.Nodes[u]].size()) ? 1 : 0;
    }
    // Every edit remeshed; those that remove defects and keep the quality, best first: the most
    // removed, then the least angle; the first that aligns as well is kept.
    std::vector<Remeshed> passed;
    // An edit that fails is tried again with the patch's inner nodes relaxed around it, once.
    const size_t original = edits.size();
    const bool relax = this->Options.RelaxSweeps > 0;
    for (size_t e = 0; e < edits.size(); ++e)
    {
      ++report.Patches;
      Remeshed trial;
      if (!this->Remesh(edits[e], before.Area, trial))
      {
        continue;
      }
      const PatchMeasures& m = trial.Measures;
      const bool good = m.MinScore >= std::min(before.MinScore, this->Options.ScoreFloor) &&
        m.BadEdges <= before.BadEdges && this->KeepsDensity(before, m);
      if (trial.Defects < defects && good)
      {
        trial.Edit = static_cast<int>(e);
        passed.push_back(std::move(trial));
      }
      else if (relax && e < original)
      {
        edits.push_back(this->Relax(edits[e], trial.Cells));
      }
    }
    std::sort(passed.begin(), passed.end(),
      [](const Remeshed& a, const Remeshed& b)
      {
        return a.Defects != b.Defects ? a.Defects < b.Defects
                                      : a.Measures.AngleSum < b.Measures.AngleSum;
      });
    int misfitBefore = -1;
    std::vector<int> outer;
    int foldsBefore = -1;
    for (const Remeshed& trial : passed)
    {
      const Edit& edit = edits[trial.Edit];
      if (foldsBefore < 0)
      {
        foldsBefore = this->SplitFolds(oldPoints, old, patch.Nodes);
      }
      if (this->SplitFolds(edit.Points, trial.Cells, edit.Global) > foldsBefore)
      {
        continue;
      }
      if (this->Options.CheckRings >= 0)
      {
        if (misfitBefore < 0)
        {
          Patch check;
          this->Gather(seeds, check, this->Options.Rings + this->Options.CheckRings);
          std::set_difference(check.Cells.begin(), check.Cells.end(), patch.Cells.begin(),
            patch.Cells.end(), std::back_inserter(outer));
          misfitBefore = this->SurroundedMisfit(oldPoints, old, patch.Nodes, outer);
        }
        const auto misfit = this->SurroundedMisfit(edit.Points, trial.Cells, edit.Global, outer);
        ++report.AlignmentChecks;
        const int slack = trial.Edit < static_cast<int>(original)
          ? this->Options.OffEdgesPerDefect
          : this->Options.RelaxedOffEdgesPerDefect;
        if (misfit > misfitBefore + slack * (defects - trial.Defects))
        {
          continue;
        }
      }
      this->Elements += trial.Measures.Elements - before.Elements;
      this->MetricCells += trial.Measures.MetricCells - before.MetricCells;
      this->Apply(patch, edit, trial);
      (edit.Kind == 0 ? report.Deleted : report.Moved)++;
      this->MarkChanged(seeds);
      return true;
    }
    return false;
  }

  void Apply(const Patch& patch, const Edit& edit, const Remeshed& mesh)
  {
    this->LastPatchNodes.clear();
    for (const int g : edit.Global)
    {
      this->LastPatchNodes.push_back(g);
    }
    for (const int c : patch.Cells)
    {
      this->RemoveCell(c);
    }
    std::vector<int> global = edit.Global;
    for (size_t u = 0; u < global.size(); ++u)
    {
      if (global[u] < 0)
      {
        global[u] = static_cast<int>(this->P.size());
        this->P.push_back(edit.Points[u]);
        this->Dead.push_back(0);
        this->NodeCells.emplace_back();
      }
      else
      {
        this->P[global[u]] = edit.Points[u];
      }
    }
    for (const int g : patch.Nodes)
    {
      if (this->NodeCells[g].empty() &&
        std::find(edit.Global.begin(), edit.Global.end(), g) == edit.Global.end())
      {
        this->Dead[g] = 1;
      }
    }
    for (const Cell& c : mesh.Cells)
    {
      Cell g = c;
      for (int j = 0; j < c.N; ++j)
      {
        g.V[j] = global[c.V[j]];
      }
      this->AddCell(g);
    }
  }

  /// The patch's nodes as an edit's starting point: every node kept in place.
  Edit Unchanged(const Patch& patch) const
  {
    Edit e;
    e.Points.reserve(patch.Nodes.size() + 1);
    for (size_t u = 0; u < patch.Nodes.size(); ++u)
    {
      e.Points.push_back(this->P[patch.Nodes[u]]);
      e.Global.push_back(patch.Nodes[u]);
      e.Outside.push_back(
        static_cast<int>(this->NodeCells[patch.Nodes[u]].size()) - patch.Inside[u]);
    }
    e.Segments = patch.Segments;
    return e;
  }

  bool TryNode(int v, DefectRepairReport& report)
  {
    this->Memo.Clear();
    Patch patch;
    if (!this->Gather({ v }, patch))
    {
      return false;
    }
    const int local =
      static_cast<int>(std::find(patch.Nodes.begin(), patch.Nodes.end(), v) - patch.Nodes.begin());
    std::vector<Edit> edits;
    // Deleted: the last node takes its place in the local numbering.
    Edit del = this->Unchanged(patch);
    const int last = static_cast<int>(del.Points.size()) - 1;
    del.Points[local] = del.Points[last];
    del.Global[local] = del.Global[last];
    del.Outside[local] = del.Outside[last];
    del.Points.pop_back();
    del.Global.pop_back();
    del.Outside.pop_back();
    for (auto& s : del.Segments)
    {
      for (int& a : s)
      {
        a = a == last ? local : a;
      }
    }
    del.Kind = 0;
    edits.push_back(std::move(del));
    const Frame f = Decompose(this->MetricAt(this->P[v]) * 0.25);
    const double t = this->Options.MoveFraction;
    for (const Vec2 d :
      { (t * f.h1) * f.e1, (-t * f.h1) * f.e1, (t * f.h2) * f.e2, (-t * f.h2) * f.e2 })
    {
      Edit move = this->Unchanged(patch);
      move.Points[local] = this->P[v] + d;
      move.Kind = 1;
      edits.push_back(std::move(move));
    }
    return this->TryEdits(patch, edits, report, { v });
  }

  /// The edited mesh, dead nodes compacted out (the fixed ones keep their indices).
  void Write()
  {
    std::vector<int> index(this->P.size(), -1);
    MixedMesh out;
    for (size_t v = 0; v < this->P.size(); ++v)
    {
      if (!this->Dead[v])
      {
        index[v] = static_cast<int>(out.Points.size());
        out.Points.push_back(this->P[v]);
      }
    }
    for (size_t c = 0; c < this->Cells.size(); ++c)
    {
      if (this->CellDead[c])
      {
        continue;
      }
      const auto& v = this->Cells[c].V;
      if (this->Cells[c].N == 4)
      {
        out.Quads.push_back({ { index[v[0]], index[v[1]], index[v[2]], index[v[3]] } });
      }
      else
      {
        out.Triangles.push_back({ { index[v[0]], index[v[1]], index[v[2]] } });
      }
    }
    this->Mesh = std::move(out);
  }
};
}

std::string DefectRepairReport::ToJson() const
{
  return "{\"Before\": " + std::to_string(this->Before) +
    ", \"After\": " + std::to_string(this->After) +
    ", \"Deleted\": " + std::to_string(this->Deleted) +
    ", \"Moved\": " + std::to_string(this->Moved) +
    ", \"Patches\": " + std::to_string(this->Patches) +
    ", \"AlignmentChecks\": " + std::to_string(this->AlignmentChecks) +
    ", \"Skipped\": " + (this->Skipped ? "true" : "false") + "}";
}

DefectRepairReport RepairLatticeDefects(MixedMesh& mesh, int fixedNodes,
  const std::function<Metric(Vec2)>& metric, const DefectRepairOptions& options,
  const std::map<std::pair<int, int>, Vec2>& boundaryMidpoints, const std::vector<char>& corners)
{
  return Repairer(mesh, fixedNodes, metric, options, boundaryMidpoints, corners).Run();
}
}
