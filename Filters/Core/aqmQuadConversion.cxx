#include "aqmQuadConversion.h"

#include "aqmPredicates.h"

#include <cmath>
#include <queue>
#include <tuple>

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
/// Smallest sine of a corner, in metric space, of a quad worth merging (corners of 17 to 163
/// degrees).
constexpr double MinimumMergeSine = 0.3;
}

double MetricScore(const std::array<Vec2, 4>& quad, const std::function<Metric(Vec2)>& metric)
{
  const Vec2 c = 0.25 * (quad[0] + quad[1] + quad[2] + quad[3]);
  const Frame f = Decompose(metric(c));
  Vec2 u[4];
  for (int j = 0; j < 4; ++j)
  {
    u[j] = f.ToUnit(quad[j] - c);
  }
  const double sine = MinCornerSine(u, 4);
  double deviation = 0.0;
  for (int j = 0; j < 4; ++j)
  {
    const Vec2 b = u[(j + 1) % 4] - u[j];
    const double angle = std::atan2(std::fabs(b.y), std::fabs(b.x)) * 180.0 / M_PI;
    deviation += 0.25 * std::min(angle, 90.0 - angle);
  }
  // A quad with a nearly flat (or nearly closed) corner is worse than its two triangles, which the
  // split turns into six quads with the angle shared: not a candidate.
  if (sine < MinimumMergeSine)
  {
    return -1.0;
  }
  return sine * (1.0 - deviation / 45.0);
}

MixedMesh MergeTriangles(const std::vector<Vec2>& points,
  const std::vector<Triangulation::Triangle>& triangles, const std::function<Metric(Vec2)>& metric,
  MergeScore scoreKind)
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
        const double score =
          scoreKind == MergeScore::Paper ? DirectionScore(x, metric) : MetricScore(x, metric);
        if (score >= 0.0)
        {
          queue.emplace(score, static_cast<int>(t), k);
        }
      }
    }
  }
  MixedMesh out;
  out.Points = points;
  std::vector<char> used(triangles.size(), 0);
  while (!queue.empty())
  {
    const auto [score, t, k] = queue.top();
    queue.pop();
    const int u = triangles[t].N[k];
    if (used[t] || used[u])
    {
      continue;
    }
    std::array<int, 4> q;
    quadOf(t, k, q);
    out.Quads.push_back(q);
    used[t] = used[u] = 1;
  }
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    if (!used[t])
    {
      out.Triangles.push_back(triangles[t].V);
    }
  }
  return out;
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
  for (const auto& q : mesh.Quads)
  {
    int m[4];
    Vec2 c{ 0.0, 0.0 };
    for (int j = 0; j < 4; ++j)
    {
      m[j] = mid(q[j], q[(j + 1) % 4]);
      c = c + 0.25 * out.Points[m[j]];
    }
    out.Points.push_back(c);
    const int ci = static_cast<int>(out.Points.size()) - 1;
    for (int j = 0; j < 4; ++j)
    {
      out.Quads.push_back({ { q[j], m[j], ci, m[(j + 3) % 4] } });
    }
  }
  for (const auto& t : mesh.Triangles)
  {
    int m[3];
    Vec2 c{ 0.0, 0.0 };
    for (int j = 0; j < 3; ++j)
    {
      m[j] = mid(t[j], t[(j + 1) % 3]);
      c = c + (1.0 / 3.0) * out.Points[m[j]];
    }
    out.Points.push_back(c);
    const int ci = static_cast<int>(out.Points.size()) - 1;
    for (int j = 0; j < 3; ++j)
    {
      out.Quads.push_back({ { t[j], m[j], ci, m[(j + 2) % 3] } });
    }
  }
  return out;
}
}
