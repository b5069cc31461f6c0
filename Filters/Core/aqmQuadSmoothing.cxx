#include "aqmQuadSmoothing.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "vtkSMPTools.h"

namespace aqm
{
namespace
{
/// Sweeps stop once fewer than this share of the free nodes moved.
constexpr double QuietShare = 0.01;

/// The metric scaled Jacobian with the metric's frame given.
double ScaledJacobian(const std::array<Vec2, 4>& quad, const Frame& f)
{
  Vec2 u[4];
  for (int j = 0; j < 4; ++j)
  {
    u[j] = f.ToUnit(quad[j]);
  }
  double q = 1.0;
  for (int j = 0; j < 4; ++j)
  {
    const Vec2 a = u[(j + 3) % 4] - u[j], b = u[(j + 1) % 4] - u[j];
    const double la = Norm(a), lb = Norm(b);
    if (la == 0.0 || lb == 0.0)
    {
      return -1.0;
    }
    // Counter-clockwise corner: b turns to a counter-clockwise, Cross(b, a) > 0.
    q = std::min(q, Cross(b, a) / (la * lb));
  }
  return q;
}
}

double MetricScaledJacobian(const std::array<Vec2, 4>& quad, const Metric& m)
{
  return ScaledJacobian(quad, Decompose(m));
}

int SmoothQuads(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric, int iterations)
{
  const size_t np = mesh.Points.size();
  std::vector<std::vector<int>> quadsOf(np);
  std::vector<std::vector<int>> neighbours(np);
  std::vector<std::pair<int, int>> edgeUse;
  edgeUse.reserve(4 * mesh.Quads.size());
  for (size_t q = 0; q < mesh.Quads.size(); ++q)
  {
    for (int j = 0; j < 4; ++j)
    {
      const int a = mesh.Quads[q][j], b = mesh.Quads[q][(j + 1) % 4];
      quadsOf[a].push_back(static_cast<int>(q));
      neighbours[a].push_back(b);
      neighbours[b].push_back(a);
      edgeUse.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::vector<char> fixed(np, 0);
  // Nodes on an edge used once are on the boundary.
  std::sort(edgeUse.begin(), edgeUse.end());
  for (size_t i = 0; i < edgeUse.size();)
  {
    size_t j = i;
    while (j < edgeUse.size() && edgeUse[j] == edgeUse[i])
    {
      ++j;
    }
    if (j - i == 1)
    {
      fixed[edgeUse[i].first] = fixed[edgeUse[i].second] = 1;
    }
    i = j;
  }
  for (const auto& t : mesh.Triangles)
  {
    for (int v : t)
    {
      fixed[v] = 1; // smoothing is for all-quad meshes; leave mixed elements alone
    }
  }
  for (auto& n : neighbours)
  {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  // The metric's frame at each quad's centroid, refreshed at every sweep (nodes move little).
  std::vector<Frame> frames(mesh.Quads.size());
  auto updateFrames = [&]()
  {
    vtkSMPTools::For(0, static_cast<vtkIdType>(mesh.Quads.size()),
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType q = b; q < e; ++q)
        {
          const auto& ids = mesh.Quads[q];
          const Vec2 c = 0.25 *
            (mesh.Points[ids[0]] + mesh.Points[ids[1]] + mesh.Points[ids[2]] + mesh.Points[ids[3]]);
          frames[q] = Decompose(metric(c));
        }
      });
  };
  auto worst = [&](int v)
  {
    double w = 1.0;
    for (int q : quadsOf[v])
    {
      const auto& ids = mesh.Quads[q];
      const std::array<Vec2, 4> x{ { mesh.Points[ids[0]], mesh.Points[ids[1]], mesh.Points[ids[2]],
        mesh.Points[ids[3]] } };
      w = std::min(w, ScaledJacobian(x, frames[q]));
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
      if (fixed[v] || neighbours[v].empty())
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
  for (int it = 0; it < iterations; ++it)
  {
    updateFrames();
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
            Vec2 target{ 0.0, 0.0 };
            for (int n : neighbours[v])
            {
              target = target + mesh.Points[n];
            }
            target = (1.0 / neighbours[v].size()) * target;
            const Vec2 old = mesh.Points[v];
            const double before = worst(v);
            // Try the full step, then shorter ones.
            for (double step : { 1.0, 0.5 })
            {
              mesh.Points[v] = old + step * (target - old);
              if (worst(v) > before + 1e-12)
              {
                accepted[k] = 1;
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
    // Stop when (almost) nothing moves any more.
    if (moved <= static_cast<int>(QuietShare * free))
    {
      break;
    }
  }
  return moves;
}
}
