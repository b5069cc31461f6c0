#include "aqmRegions.h"

#include "aqmError.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

namespace aqm
{
namespace
{
/// Points matched within a tolerance: a bin grid of bins four tolerances wide, the 3 x 3 bins
/// around a query searched.
class Welder
{
public:
  explicit Welder(double tol)
    : Tol(tol)
    , Bin(4.0 * tol)
  {
  }
  /// The index given with the first point added within the tolerance of p, or -1.
  int Find(Vec2 p) const
  {
    const auto [i, j] = this->Key(p);
    for (long long di = -1; di <= 1; ++di)
    {
      for (long long dj = -1; dj <= 1; ++dj)
      {
        const auto found = this->Bins.find({ i + di, j + dj });
        if (found == this->Bins.end())
        {
          continue;
        }
        for (const auto& [q, index] : found->second)
        {
          if (Norm(q - p) <= this->Tol)
          {
            return index;
          }
        }
      }
    }
    return -1;
  }
  void Add(Vec2 p, int index) { this->Bins[this->Key(p)].emplace_back(p, index); }

private:
  std::pair<long long, long long> Key(Vec2 p) const
  {
    return { static_cast<long long>(std::floor(p.x / this->Bin)),
      static_cast<long long>(std::floor(p.y / this->Bin)) };
  }
  double Tol, Bin;
  std::map<std::pair<long long, long long>, std::vector<std::pair<Vec2, int>>> Bins;
};

/// Whether each point of the mesh ends an edge that is in one element only.
std::vector<char> BoundaryPoints(const MixedMesh& mesh)
{
  std::vector<std::pair<int, int>> edges;
  auto add = [&edges](const int* ids, int n)
  {
    for (int k = 0; k < n; ++k)
    {
      const int a = ids[k], b = ids[(k + 1) % n];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  };
  for (const auto& q : mesh.Quads)
  {
    add(q.data(), 4);
  }
  for (const auto& t : mesh.Triangles)
  {
    add(t.data(), 3);
  }
  std::sort(edges.begin(), edges.end());
  std::vector<char> out(mesh.Points.size(), 0);
  for (size_t i = 0; i < edges.size();)
  {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
    {
      ++j;
    }
    if (j - i == 1)
    {
      out[edges[i].first] = out[edges[i].second] = 1;
    }
    i = j;
  }
  return out;
}

/// The regions' packings as one: the nodes on an interface once, and the nodes on the whole
/// domain's boundary first, loop by loop in loop order, as a packing of `whole` has them.
RectanglePacking JoinPackings(
  const Domain& whole, const std::vector<RectanglePacking>& packings, double tol)
{
  PackedNodes all;
  std::vector<char> fromBoundary;
  std::vector<char> corner;
  Welder welder(tol);
  for (const RectanglePacking& p : packings)
  {
    const size_t nb = p.Boundary.Nodes.size();
    std::vector<std::pair<Vec2, int>> added;
    for (size_t i = 0; i < p.Nodes.X.size(); ++i)
    {
      if (i < nb && welder.Find(p.Nodes.X[i]) >= 0)
      {
        continue;
      }
      if (i < nb)
      {
        added.emplace_back(p.Nodes.X[i], static_cast<int>(all.X.size()));
      }
      all.X.push_back(p.Nodes.X[i]);
      all.Frames.push_back(p.Nodes.Frames[i]);
      all.Kind.push_back(p.Nodes.Kind[i]);
      fromBoundary.push_back(i < nb);
      corner.push_back(i < nb && p.Boundary.Nodes[i].Corner);
    }
    for (const auto& [x, index] : added)
    {
      welder.Add(x, index);
    }
  }
  RectanglePacking out;
  // The whole boundary's nodes, by their place along its loops.
  std::vector<std::vector<std::pair<std::pair<int, double>, int>>> along(whole.GetLoops().size());
  std::vector<BoundaryNode> onWhole(all.X.size());
  for (size_t i = 0; i < all.X.size(); ++i)
  {
    const Domain::BoundaryPoint b = whole.Nearest(all.X[i], tol, false);
    if (!fromBoundary[i] || b.Loop < 0 || !(b.Distance <= tol))
    {
      continue;
    }
    BoundaryNode& n = onWhole[i];
    n.X = all.X[i];
    n.Loop = b.Loop;
    n.Segment = b.Index;
    n.T = b.T;
    if (n.T >= 1.0)
    {
      n.Segment = (n.Segment + 1) % static_cast<int>(whole.GetLoops()[b.Loop].size());
      n.T = 0.0;
    }
    n.Corner = corner[i];
    along[b.Loop].push_back({ { n.Segment, n.T }, static_cast<int>(i) });
  }
  std::vector<int> order;
  out.Boundary.LoopNodes.resize(along.size());
  for (size_t l = 0; l < along.size(); ++l)
  {
    std::sort(along[l].begin(), along[l].end());
    for (const auto& entry : along[l])
    {
      out.Boundary.LoopNodes[l].push_back(static_cast<int>(order.size()));
      out.Boundary.Nodes.push_back(onWhole[entry.second]);
      order.push_back(entry.second);
    }
  }
  std::vector<char> taken(all.X.size(), 0);
  for (int i : order)
  {
    taken[i] = 1;
  }
  for (size_t i = 0; i < all.X.size(); ++i)
  {
    if (!taken[i])
    {
      order.push_back(static_cast<int>(i));
    }
  }
  for (int i : order)
  {
    out.Nodes.X.push_back(all.X[i]);
    out.Nodes.Frames.push_back(all.Frames[i]);
    out.Nodes.Kind.push_back(all.Kind[i]);
  }
  for (const RectanglePacking& p : packings)
  {
    PackedNodes& n = out.Nodes;
    n.Iterations = std::max(n.Iterations, p.Nodes.Iterations);
    n.InitialCount += p.Nodes.InitialCount;
    n.PhaseGridNodes += p.Nodes.PhaseGridNodes;
    n.LastMove = std::max(n.LastMove, p.Nodes.LastMove);
    n.InitialSeconds += p.Nodes.InitialSeconds;
    n.DynamicsSeconds += p.Nodes.DynamicsSeconds;
    n.PopulationSeconds += p.Nodes.PopulationSeconds;
    n.FinalSeconds += p.Nodes.FinalSeconds;
    out.PredictedCount += p.PredictedCount;
  }
  if (!packings.empty())
  {
    out.Nodes.PhaseStatus = packings.front().Nodes.PhaseStatus;
  }
  return out;
}
}

RegionMesh MeshRegions(const Domain& whole, const std::vector<Domain>& regions,
  const MetricField& field, const QuadMesherSettings& settings, const std::vector<int>& labels)
{
  RegionMesh out;
  QuadMesh& joined = out.Mesh;
  const double tol = 1e-9 * Norm(whole.GetHi() - whole.GetLo());
  Welder welder(tol);
  std::vector<RectanglePacking> packings;
  std::vector<int> shared; ///< points welded: on an interface
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> triangleRegion;
  const double count = static_cast<double>(regions.size());
  // The node limit holds for the whole mesh, before any region is packed.
  double predicted = 0.0;
  for (const Domain& region : regions)
  {
    predicted += PredictNodeCount(region, PackingMetric(field));
  }
  CheckNodeCount(predicted, settings.Packing.MaximumNodes);
  for (size_t r = 0; r < regions.size(); ++r)
  {
    QuadMesherSettings s = settings;
    if (settings.Progress)
    {
      // MeshQuads reports 0 to 0.9; the regions share that range in turn.
      s.Progress = [&settings, r, count](const char* stage, double f)
      { return settings.Progress(stage, 0.9 * (r + f / 0.9) / count); };
    }
    QuadMesh q;
    try
    {
      q = MeshQuads(regions[r], field, s);
    }
    catch (const InputError& e)
    {
      const int name = r < labels.size() ? labels[r] : static_cast<int>(r);
      throw InputError("region " + std::to_string(name) + ": " + e.what());
    }
    // The points: a boundary point that an earlier region has is that region's.
    const std::vector<char> boundary = BoundaryPoints(q.Mesh);
    std::vector<int> index(q.Mesh.Points.size());
    std::vector<std::pair<Vec2, int>> added;
    for (size_t v = 0; v < q.Mesh.Points.size(); ++v)
    {
      const Vec2 p = q.Mesh.Points[v];
      const int found = boundary[v] ? welder.Find(p) : -1;
      if (found >= 0)
      {
        index[v] = found;
        shared.push_back(found);
        continue;
      }
      index[v] = static_cast<int>(joined.Mesh.Points.size());
      joined.Mesh.Points.push_back(p);
      if (boundary[v])
      {
        added.emplace_back(p, index[v]);
      }
    }
    for (const auto& [p, i] : added)
    {
      welder.Add(p, i);
    }
    for (const auto& quad : q.Mesh.Quads)
    {
      joined.Mesh.Quads.push_back(
        { index[quad[0]], index[quad[1]], index[quad[2]], index[quad[3]] });
      out.CellRegion.push_back(static_cast<int>(r));
    }
    for (const auto& t : q.Mesh.Triangles)
    {
      triangles.push_back({ index[t[0]], index[t[1]], index[t[2]] });
      triangleRegion.push_back(static_cast<int>(r));
    }
    joined.MetricFlips += q.MetricFlips;
    joined.SmoothingMoves += q.SmoothingMoves;
    joined.Recuts += q.Recuts;
    joined.Rotations += q.Rotations;
    joined.AlignmentMoves += q.AlignmentMoves;
    joined.Defects.Before += q.Defects.Before;
    joined.Defects.After += q.Defects.After;
    joined.Defects.Deleted += q.Defects.Deleted;
    joined.Defects.Moved += q.Defects.Moved;
    joined.Defects.Patches += q.Defects.Patches;
    joined.Defects.AlignmentChecks += q.Defects.AlignmentChecks;
    joined.Defects.Skipped = joined.Defects.Skipped || q.Defects.Skipped;
    // The report of the largest region's solve stands for all.
    if (r == 0 || q.GlobalAlignment.FreeNodes > joined.GlobalAlignment.FreeNodes)
    {
      joined.GlobalAlignment = q.GlobalAlignment;
    }
    joined.PackSeconds += q.PackSeconds;
    joined.TriangulateSeconds += q.TriangulateSeconds;
    joined.MergeSeconds += q.MergeSeconds;
    joined.SplitSeconds += q.SplitSeconds;
    joined.SmoothSeconds += q.SmoothSeconds;
    packings.push_back(std::move(q.Packing));
  }
  joined.Mesh.Triangles = std::move(triangles);
  out.CellRegion.insert(out.CellRegion.end(), triangleRegion.begin(), triangleRegion.end());
  // The interfaces' points: each region's boundary points that another region shares.
  out.OnInterface.assign(joined.Mesh.Points.size(), 0);
  for (const int p : shared)
  {
    out.OnInterface[p] = 1;
  }
  joined.Packing = JoinPackings(whole, packings, tol);
  return out;
}
}
