#include "aqmMeshQuality.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace aqm
{
namespace
{
double Percentile(std::vector<double> v, double q)
{
  if (v.empty())
  {
    return 0.0;
  }
  const size_t k =
    std::min(v.size() - 1, static_cast<size_t>(std::floor(q * (v.size() - 1) + 0.5)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

/// Minimum over the corners of the sine of the corner angle (negative if a corner is reflex), for a
/// counter-clockwise polygon.
double MinSine(const Vec2* x, int n)
{
  double q = 1.0;
  for (int j = 0; j < n; ++j)
  {
    const Vec2 a = x[(j + n - 1) % n] - x[j], b = x[(j + 1) % n] - x[j];
    const double la = Norm(a), lb = Norm(b);
    if (la == 0.0 || lb == 0.0)
    {
      return -1.0;
    }
    q = std::min(q, Cross(b, a) / (la * lb));
  }
  return q;
}

double AngleToAxes(Vec2 d, const Frame& f)
{
  const double a = std::atan2(std::fabs(Dot(d, f.e2)), std::fabs(Dot(d, f.e1))) * 180.0 / M_PI;
  return std::min(a, 90.0 - a);
}
}

Metric LogMean(const Metric* const* tensors, int n)
{
  Metric l{ 0.0, 0.0, 0.0 };
  for (int k = 0; k < n; ++k)
  {
    l = l + Log(*tensors[k]) * (1.0 / n);
  }
  return Exp(l);
}

MeshQuality ComputeMeshQuality(const MixedMesh& mesh, const std::vector<Metric>& metrics)
{
  MeshQuality q;
  q.Quads = static_cast<int>(mesh.Quads.size());
  q.Triangles = static_cast<int>(mesh.Triangles.size());
  const int nc = q.Quads + q.Triangles;
  q.CellMetricJacobian.assign(nc, 0.0);
  q.CellPhysicalJacobian.assign(nc, 0.0);
  q.CellEdgeRatio.assign(nc, 0.0);
  q.CellAlignment.assign(nc, 0.0);

  // Edges, once each, with their metric length and alignment.
  std::map<std::pair<int, int>, std::pair<double, double>> edges; // -> (length, angle)
  std::map<std::pair<int, int>, int> use;
  auto edgeOf = [&](int a, int b)
  {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    ++use[key];
    auto it = edges.find(key);
    if (it != edges.end())
    {
      return it->second;
    }
    const Metric* t[2] = { &metrics[a], &metrics[b] };
    const Metric m = LogMean(t, 2);
    const Vec2 d = mesh.Points[b] - mesh.Points[a];
    const auto value = std::make_pair(m.Length(d), AngleToAxes(d, Decompose(m)));
    edges.emplace(key, value);
    return value;
  };
  std::vector<double> metricJ, physicalJ;
  auto element = [&](const int* ids, int n, int cell)
  {
    Vec2 x[4], u[4];
    const Metric* t[4];
    for (int j = 0; j < n; ++j)
    {
      x[j] = mesh.Points[ids[j]];
      t[j] = &metrics[ids[j]];
    }
    const Metric m = LogMean(t, n);
    const Frame f = Decompose(m);
    Vec2 c{ 0.0, 0.0 };
    for (int j = 0; j < n; ++j)
    {
      c = c + (1.0 / n) * x[j];
    }
    double area = 0.0;
    for (int j = 0; j < n; ++j)
    {
      u[j] = f.ToUnit(x[j] - c);
      area += Cross(x[j], x[(j + 1) % n]);
    }
    q.MetricArea += 0.5 * area * std::sqrt(m.Det());
    // Triangles: the best sine is sin 60 degrees; scale so that an equilateral triangle gives 1.
    const double scale = n == 3 ? 2.0 / std::sqrt(3.0) : 1.0;
    q.CellMetricJacobian[cell] = std::min(1.0, scale * MinSine(u, n));
    q.CellPhysicalJacobian[cell] = std::min(1.0, scale * MinSine(x, n));
    double ratio = 1.0, align = 0.0;
    for (int j = 0; j < n; ++j)
    {
      const auto e = edgeOf(ids[j], ids[(j + 1) % n]);
      ratio = std::max(ratio, std::max(e.first, 1.0 / std::max(e.first, 1e-300)));
      align = std::max(align, e.second);
    }
    q.CellEdgeRatio[cell] = ratio;
    q.CellAlignment[cell] = align;
    if (n == 4)
    {
      metricJ.push_back(q.CellMetricJacobian[cell]);
      physicalJ.push_back(q.CellPhysicalJacobian[cell]);
    }
  };
  for (int k = 0; k < q.Quads; ++k)
  {
    element(mesh.Quads[k].data(), 4, k);
  }
  for (int k = 0; k < q.Triangles; ++k)
  {
    element(mesh.Triangles[k].data(), 3, q.Quads + k);
  }

  std::vector<double> lengths, angles;
  int inBand = 0;
  for (const auto& e : edges)
  {
    lengths.push_back(e.second.first);
    angles.push_back(e.second.second);
    inBand += e.second.first >= M_SQRT1_2 && e.second.first <= M_SQRT2;
  }
  q.Edges = static_cast<int>(edges.size());
  if (!lengths.empty())
  {
    q.EdgeLengthMin = *std::min_element(lengths.begin(), lengths.end());
    q.EdgeLengthMax = *std::max_element(lengths.begin(), lengths.end());
    q.EdgeLengthMedian = Percentile(lengths, 0.5);
    q.EdgesInBand = static_cast<double>(inBand) / lengths.size();
  }
  q.AlignmentMedian = Percentile(angles, 0.5);
  q.AlignmentP90 = Percentile(angles, 0.9);
  auto summarize = [](const std::vector<double>& v, double& mn, double& mean, double& above)
  {
    if (v.empty())
    {
      return;
    }
    mn = *std::min_element(v.begin(), v.end());
    double s = 0.0;
    int a = 0;
    for (double x : v)
    {
      s += x;
      a += x > 0.5;
    }
    mean = s / v.size();
    above = static_cast<double>(a) / v.size();
  };
  summarize(metricJ, q.MetricJacobianMin, q.MetricJacobianMean, q.MetricJacobianAbove05);
  summarize(physicalJ, q.PhysicalJacobianMin, q.PhysicalJacobianMean, q.PhysicalJacobianAbove05);
  q.ElementsOverMetricArea = q.MetricArea > 0.0 ? nc / q.MetricArea : 0.0;

  // Valence of interior vertices (those not on an edge used once).
  std::vector<int> valence(mesh.Points.size(), 0);
  std::vector<char> boundary(mesh.Points.size(), 0), used(mesh.Points.size(), 0);
  for (const auto& e : use)
  {
    ++valence[e.first.first];
    ++valence[e.first.second];
    used[e.first.first] = used[e.first.second] = 1;
    if (e.second == 1)
    {
      boundary[e.first.first] = boundary[e.first.second] = 1;
    }
  }
  int irregular = 0;
  for (size_t v = 0; v < mesh.Points.size(); ++v)
  {
    if (used[v] && !boundary[v])
    {
      ++q.InteriorVertices;
      irregular += valence[v] != 4;
    }
  }
  q.IrregularVertices =
    q.InteriorVertices > 0 ? static_cast<double>(irregular) / q.InteriorVertices : 0.0;
  return q;
}

std::string MeshQuality::ToJson() const
{
  std::ostringstream o;
  o.precision(6);
  o << "{\"Quads\": " << Quads << ", \"Triangles\": " << Triangles << ", \"Edges\": " << Edges
    << ", \"EdgeLengthMin\": " << EdgeLengthMin << ", \"EdgeLengthMedian\": " << EdgeLengthMedian
    << ", \"EdgeLengthMax\": " << EdgeLengthMax << ", \"EdgesInBand\": " << EdgesInBand
    << ", \"MetricJacobianMin\": " << MetricJacobianMin
    << ", \"MetricJacobianMean\": " << MetricJacobianMean
    << ", \"MetricJacobianAbove05\": " << MetricJacobianAbove05
    << ", \"PhysicalJacobianMin\": " << PhysicalJacobianMin
    << ", \"PhysicalJacobianMean\": " << PhysicalJacobianMean
    << ", \"PhysicalJacobianAbove05\": " << PhysicalJacobianAbove05
    << ", \"AlignmentMedian\": " << AlignmentMedian << ", \"AlignmentP90\": " << AlignmentP90
    << ", \"MetricArea\": " << MetricArea
    << ", \"ElementsOverMetricArea\": " << ElementsOverMetricArea
    << ", \"IrregularVertices\": " << IrregularVertices << "}";
  return o.str();
}
}
