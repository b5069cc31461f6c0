#include "aqmMeshQuality.h"

#include "aqmStatistics.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "vtkSMPTools.h"
#include <sstream>

namespace aqm
{
namespace
{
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
  auto cellIds = [&](int c, int* ids)
  {
    if (c < q.Quads)
    {
      std::copy(mesh.Quads[c].begin(), mesh.Quads[c].end(), ids);
      return 4;
    }
    std::copy(mesh.Triangles[c - q.Quads].begin(), mesh.Triangles[c - q.Quads].end(), ids);
    return 3;
  };

  // log M at the points, once.
  const vtkIdType np = static_cast<vtkIdType>(mesh.Points.size());
  std::vector<Metric> logs(np);
  vtkSMPTools::For(0, np,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        logs[i] = Log(metrics[i]);
      }
    });

  // Edges (with their multiplicity, for the valences), sorted; then measured once each.
  std::vector<std::pair<int, int>> uses;
  uses.reserve(4 * mesh.Quads.size() + 3 * mesh.Triangles.size());
  for (int c = 0; c < nc; ++c)
  {
    int ids[4];
    const int n = cellIds(c, ids);
    for (int j = 0; j < n; ++j)
    {
      uses.emplace_back(std::min(ids[j], ids[(j + 1) % n]), std::max(ids[j], ids[(j + 1) % n]));
    }
  }
  std::sort(uses.begin(), uses.end());
  std::vector<std::pair<int, int>> edges = uses;
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  q.Edges = static_cast<int>(edges.size());
  std::vector<double> lengths(edges.size()), angles(edges.size());
  vtkSMPTools::For(0, static_cast<vtkIdType>(edges.size()),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType k = b; k < e; ++k)
      {
        const int a = edges[k].first, c = edges[k].second;
        const Metric m = Exp((logs[a] + logs[c]) * 0.5);
        const Vec2 d = mesh.Points[c] - mesh.Points[a];
        lengths[k] = m.Length(d);
        angles[k] = AngleToAxes(d, Decompose(m));
      }
    });
  auto edgeIndex = [&](int a, int b)
  {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    return static_cast<size_t>(std::lower_bound(edges.begin(), edges.end(), key) - edges.begin());
  };

  // Elements.
  std::vector<double> area(nc, 0.0);
  vtkSMPTools::For(0, nc,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        int ids[4];
        const int n = cellIds(static_cast<int>(c), ids);
        Vec2 x[4], u[4];
        Metric l{ 0.0, 0.0, 0.0 };
        Vec2 centre{ 0.0, 0.0 };
        for (int j = 0; j < n; ++j)
        {
          x[j] = mesh.Points[ids[j]];
          l = l + logs[ids[j]] * (1.0 / n);
          centre = centre + (1.0 / n) * x[j];
        }
        const Metric m = Exp(l);
        const Frame f = Decompose(m);
        double a = 0.0;
        for (int j = 0; j < n; ++j)
        {
          u[j] = f.ToUnit(x[j] - centre);
          a += Cross(x[j], x[(j + 1) % n]);
        }
        area[c] = 0.5 * a * std::sqrt(m.Det());
        // Triangles: the best sine is sin 60 degrees; scale so that an equilateral triangle
        // gives 1.
        const double scale = n == 3 ? 2.0 / std::sqrt(3.0) : 1.0;
        q.CellMetricJacobian[c] = std::min(1.0, scale * MinCornerSine(u, n));
        q.CellPhysicalJacobian[c] = std::min(1.0, scale * MinCornerSine(x, n));
        double ratio = 1.0, align = 0.0;
        for (int j = 0; j < n; ++j)
        {
          const size_t k = edgeIndex(ids[j], ids[(j + 1) % n]);
          ratio = std::max(ratio, std::max(lengths[k], 1.0 / std::max(lengths[k], 1e-300)));
          align = std::max(align, angles[k]);
        }
        q.CellEdgeRatio[c] = ratio;
        q.CellAlignment[c] = align;
      }
    });
  for (double a : area)
  {
    q.MetricArea += a;
  }
  const std::vector<double> metricJ(
    q.CellMetricJacobian.begin(), q.CellMetricJacobian.begin() + q.Quads);
  const std::vector<double> physicalJ(
    q.CellPhysicalJacobian.begin(), q.CellPhysicalJacobian.begin() + q.Quads);

  int inBand = 0;
  for (double l : lengths)
  {
    inBand += l >= M_SQRT1_2 && l <= M_SQRT2;
  }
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
  std::vector<int> valence(np, 0);
  std::vector<char> boundary(np, 0), used(np, 0);
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i;
    while (j < uses.size() && uses[j] == uses[i])
    {
      ++j;
    }
    const int a = uses[i].first, b = uses[i].second;
    ++valence[a];
    ++valence[b];
    used[a] = used[b] = 1;
    if (j - i == 1)
    {
      boundary[a] = boundary[b] = 1;
    }
    i = j;
  }
  int irregular = 0;
  for (vtkIdType v = 0; v < np; ++v)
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
