#include "aqmQuadSmoothing.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace aqm
{
double MetricScaledJacobian(const std::array<Vec2, 4>& quad, const Metric& m)
{
  const Frame f = Decompose(m);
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

int SmoothQuads(MixedMesh& mesh, const std::function<Metric(Vec2)>& metric, int iterations)
{
  const size_t np = mesh.Points.size();
  std::vector<std::vector<int>> quadsOf(np);
  std::vector<std::vector<int>> neighbours(np);
  std::map<std::pair<int, int>, int> edgeUse;
  for (size_t q = 0; q < mesh.Quads.size(); ++q)
  {
    for (int j = 0; j < 4; ++j)
    {
      const int a = mesh.Quads[q][j], b = mesh.Quads[q][(j + 1) % 4];
      quadsOf[a].push_back(static_cast<int>(q));
      neighbours[a].push_back(b);
      neighbours[b].push_back(a);
      ++edgeUse[{ std::min(a, b), std::max(a, b) }];
    }
  }
  std::vector<char> fixed(np, 0);
  for (const auto& e : edgeUse)
  {
    if (e.second == 1)
    {
      fixed[e.first.first] = fixed[e.first.second] = 1;
    }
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
  auto worst = [&](int v)
  {
    double w = 1.0;
    for (int q : quadsOf[v])
    {
      const auto& ids = mesh.Quads[q];
      const std::array<Vec2, 4> x{ { mesh.Points[ids[0]], mesh.Points[ids[1]], mesh.Points[ids[2]],
        mesh.Points[ids[3]] } };
      w = std::min(w, MetricScaledJacobian(x, metric(0.25 * (x[0] + x[1] + x[2] + x[3]))));
    }
    return w;
  };
  int moves = 0;
  for (int it = 0; it < iterations; ++it)
  {
    int moved = 0;
    for (size_t v = 0; v < np; ++v)
    {
      if (fixed[v] || neighbours[v].empty())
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
      const double before = worst(static_cast<int>(v));
      // Try the full step, then shorter ones.
      for (double step : { 1.0, 0.5, 0.25 })
      {
        mesh.Points[v] = old + step * (target - old);
        if (worst(static_cast<int>(v)) > before + 1e-12)
        {
          ++moved;
          break;
        }
        mesh.Points[v] = old;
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
