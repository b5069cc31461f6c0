#include "aqmMeshQuality.h"

#include "aqmStatistics.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "vtkSMPTools.h"
#include <sstream>

namespace aqm
{
double AngleToAxes(Vec2 d, const Frame& f)
{
  const double a = std::atan2(std::fabs(Dot(d, f.e2)), std::fabs(Dot(d, f.e1))) * 180.0 / M_PI;
  return std::min(a, 90.0 - a);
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

double CellMetricSine(const Vec2* x, int n, const Metric& meanLog, Metric& m)
{
  m = Exp(meanLog);
  const Frame f = Decompose(m);
  Vec2 centre{ 0.0, 0.0 };
  for (int j = 0; j < n; ++j)
  {
    centre = centre + (1.0 / n) * x[j];
  }
  Vec2 u[4];
  for (int j = 0; j < n; ++j)
  {
    u[j] = f.ToUnit(x[j] - centre);
  }
  return MinCornerSine(u, n);
}

MeshQuality ComputeMeshQuality(const MixedMesh& mesh, const MetricField& field)
{
  std::vector<Metric> metrics(mesh.Points.size());
  vtkSMPTools::For(0, static_cast<vtkIdType>(metrics.size()),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        metrics[i] = field.At(mesh.Points[i]);
      }
    });
  return ComputeMeshQuality(mesh, metrics);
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

  // Edges, in (smaller node, larger node) order, with the number of cells on each (for the
  // valences) and the edge of every cell side (side j of cell c is 4 c + j): the sides grouped by
  // their smaller node (a counting sort), then sorted by the larger one. Then measured once each.
  std::vector<int> start(np + 1, 0);
  for (int c = 0; c < nc; ++c)
  {
    int ids[4];
    const int n = cellIds(c, ids);
    for (int j = 0; j < n; ++j)
    {
      ++start[std::min(ids[j], ids[(j + 1) % n]) + 1];
    }
  }
  for (vtkIdType v = 0; v < np; ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<std::pair<int, int>> sides(start[np]); // (larger node, side)
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int c = 0; c < nc; ++c)
    {
      int ids[4];
      const int n = cellIds(c, ids);
      for (int j = 0; j < n; ++j)
      {
        const int lo = std::min(ids[j], ids[(j + 1) % n]), hi = std::max(ids[j], ids[(j + 1) % n]);
        sides[fill[lo]++] = { hi, 4 * c + j };
      }
    }
  }
  std::vector<std::pair<int, int>> edges;
  std::vector<int> cellsOnEdge, sideEdge(4 * static_cast<size_t>(nc), -1);
  edges.reserve(sides.size() / 2 + 1);
  for (vtkIdType v = 0; v < np; ++v)
  {
    std::sort(sides.begin() + start[v], sides.begin() + start[v + 1]);
    for (int i = start[v]; i < start[v + 1]; ++i)
    {
      if (i == start[v] || sides[i].first != sides[i - 1].first)
      {
        edges.emplace_back(static_cast<int>(v), sides[i].first);
        cellsOnEdge.push_back(0);
      }
      ++cellsOnEdge.back();
      sideEdge[sides[i].second] = static_cast<int>(edges.size()) - 1;
    }
  }
  std::vector<std::pair<int, int>>().swap(sides);
  std::vector<int>().swap(start);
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
        const Frame f = Decompose(m);
        angles[k] = f.Isotropic() ? -1.0 : AngleToAxes(d, f); // -1: no axes
      }
    });
  // Elements.
  std::vector<double> area(nc, 0.0);
  vtkSMPTools::For(0, nc,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        int ids[4];
        const int n = cellIds(static_cast<int>(c), ids);
        Vec2 x[4];
        Metric l{ 0.0, 0.0, 0.0 };
        for (int j = 0; j < n; ++j)
        {
          x[j] = mesh.Points[ids[j]];
          l = l + logs[ids[j]] * (1.0 / n);
        }
        Metric m;
        const double sine = CellMetricSine(x, n, l, m);
        double a = 0.0;
        for (int j = 0; j < n; ++j)
        {
          a += Cross(x[j], x[(j + 1) % n]);
        }
        area[c] = 0.5 * a * std::sqrt(m.Det());
        // Triangles: the best sine is sin 60 degrees; scale so that an equilateral triangle
        // gives 1.
        const double scale = n == 3 ? 2.0 / std::sqrt(3.0) : 1.0;
        q.CellMetricJacobian[c] = std::min(1.0, scale * sine);
        q.CellPhysicalJacobian[c] = std::min(1.0, scale * MinCornerSine(x, n));
        double ratio = 1.0, align = -1.0; // -1: no edge with axes yet
        for (int j = 0; j < n; ++j)
        {
          const size_t k = sideEdge[4 * c + j];
          ratio = std::max(ratio, std::max(lengths[k], 1.0 / std::max(lengths[k], 1e-300)));
          align = std::max(align, angles[k]);
        }
        q.CellEdgeRatio[c] = ratio;
        q.CellAlignment[c] = align >= 0.0 ? align : std::nan(""); // NaN: no axes at all
      }
    });
  for (double a : area)
  {
    q.MetricArea += a;
  }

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
  {
    // The edges with axes (angle -1: none), and those of them more than the targets' 10 degrees
    // off, on the boundary too.
    std::vector<double> aligned;
    aligned.reserve(angles.size());
    int off = 0, boundaryOff = 0;
    for (size_t k = 0; k < angles.size(); ++k)
    {
      if (angles[k] < 0.0)
      {
        continue;
      }
      aligned.push_back(angles[k]);
      off += angles[k] > 10.0;
      boundaryOff += angles[k] > 10.0 && cellsOnEdge[k] == 1;
    }
    q.IsotropicEdges =
      angles.empty() ? 0.0 : static_cast<double>(angles.size() - aligned.size()) / angles.size();
    q.AlignmentMedian = Percentile(aligned, 0.5);
    q.AlignmentP90 = Percentile(aligned, 0.9);
    if (!aligned.empty())
    {
      q.EdgesOff10Degrees = static_cast<double>(off) / aligned.size();
      q.BoundaryEdgesOff10Degrees = static_cast<double>(boundaryOff) / aligned.size();
    }
  }
  // Over the quads (the first q.Quads cells).
  auto summarize = [&](const std::vector<double>& v, double& mn, double& mean, double& above)
  {
    if (q.Quads == 0)
    {
      return;
    }
    mn = *std::min_element(v.begin(), v.begin() + q.Quads);
    double s = 0.0;
    int a = 0;
    for (int c = 0; c < q.Quads; ++c)
    {
      s += v[c];
      a += v[c] > 0.5;
    }
    mean = s / q.Quads;
    above = static_cast<double>(a) / q.Quads;
  };
  summarize(
    q.CellMetricJacobian, q.MetricJacobianMin, q.MetricJacobianMean, q.MetricJacobianAbove05);
  summarize(q.CellPhysicalJacobian, q.PhysicalJacobianMin, q.PhysicalJacobianMean,
    q.PhysicalJacobianAbove05);
  q.ElementsOverMetricArea = q.MetricArea > 0.0 ? nc / q.MetricArea : 0.0;

  // Valence of interior vertices (those not on an edge used once).
  std::vector<int> valence(np, 0);
  std::vector<char> boundary(np, 0), used(np, 0);
  for (size_t k = 0; k < edges.size(); ++k)
  {
    const int a = edges[k].first, b = edges[k].second;
    ++valence[a];
    ++valence[b];
    used[a] = used[b] = 1;
    if (cellsOnEdge[k] == 1)
    {
      boundary[a] = boundary[b] = 1;
    }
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
    << ", \"IsotropicEdges\": " << IsotropicEdges
    << ", \"EdgesOff10Degrees\": " << EdgesOff10Degrees
    << ", \"BoundaryEdgesOff10Degrees\": " << BoundaryEdgesOff10Degrees
    << ", \"MetricArea\": " << MetricArea
    << ", \"ElementsOverMetricArea\": " << ElementsOverMetricArea
    << ", \"IrregularVertices\": " << IrregularVertices << "}";
  return o.str();
}
}
