#include "aqmVTKInput.h"

#include "Core/aqmError.h"
#include "Core/aqmPeriodic.h"
#include "Core/aqmPredicates.h"
#include "Core/aqmTriangulation.h"

#include "vtkAlgorithm.h"
#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace aqm
{
namespace
{
std::string PointName(vtkIdType id, const double x[3])
{
  std::ostringstream o;
  o << "point " << id << " (" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  return o.str();
}

/// Throws unless z, from zlo to zhi, is constant to 1e-9 of the extent (`diag`) or of |z|.
void CheckPlanar(double zlo, double zhi, double diag)
{
  if (zhi - zlo > 1e-9 * std::max({ diag, std::fabs(zlo), std::fabs(zhi) }))
  {
    throw InputError("the input is not planar in the XY plane: z varies from " +
      std::to_string(zlo) + " to " + std::to_string(zhi));
  }
}

vtkDataArray* FindPointArray(vtkDataSet* pd, const std::string& name, const char* role)
{
  if (IsNoArray(name))
  {
    throw InputError(std::string("no ") + role + " array was chosen");
  }
  vtkDataArray* a = pd->GetPointData()->GetArray(name.c_str());
  if (!a)
  {
    if (pd->GetCellData()->GetArray(name.c_str()))
    {
      throw InputError(
        "the " + std::string(role) + " array '" + name + "' is cell data; it must be point data");
    }
    throw InputError("the input has no point array named '" + name + "' (" + role + ")");
  }
  return a;
}

/// Metric at every point of the input (world units, final size), or an error naming the point.
class MetricReader
{
public:
  MetricReader(vtkDataSet* pd, const MetricOptions& o, double diagonal)
    : Options(o)
  {
    if (o.Mode == 1)
    {
      this->Tensor = FindPointArray(pd, o.TensorArray, "tensor");
      const int nc = this->Tensor->GetNumberOfComponents();
      if (nc != 9 && nc != 6)
      {
        throw InputError("the tensor array '" + o.TensorArray + "' has " + std::to_string(nc) +
          " components; 9 (full) or 6 (symmetric XX YY ZZ XY YZ XZ) are needed");
      }
    }
    else if (o.Mode == 2)
    {
      this->Direction = FindPointArray(pd, o.DirectionArray, "direction");
      const int nc = this->Direction->GetNumberOfComponents();
      if (nc != 2 && nc != 3)
      {
        throw InputError("the direction array '" + o.DirectionArray + "' has " +
          std::to_string(nc) + " components; 2 or 3 are needed");
      }
      if (!IsNoArray(o.SizeArray))
      {
        this->Size = FindPointArray(pd, o.SizeArray, "size");
      }
      if (!IsNoArray(o.AspectRatioArray))
      {
        this->Aspect = FindPointArray(pd, o.AspectRatioArray, "aspect ratio");
      }
      for (vtkDataArray* a : { this->Size, this->Aspect })
      {
        if (a && a->GetNumberOfComponents() != 1)
        {
          throw InputError(std::string("the array '") + a->GetName() + "' has " +
            std::to_string(a->GetNumberOfComponents()) + " components; a scalar is needed");
        }
      }
    }
    this->ConstantSize = o.UniformSize > 0.0 ? o.UniformSize : diagonal / 30.0;
    if (!(this->ConstantSize > 0.0) || !std::isfinite(this->ConstantSize))
    {
      throw InputError("the size must be positive");
    }
    if (!(o.UniformAspectRatio >= 1.0) || !std::isfinite(o.UniformAspectRatio))
    {
      throw InputError("the aspect ratio must be at least 1");
    }
  }

  bool IsUniform() const { return this->Options.Mode == 0; }

  Metric Uniform() const
  {
    const double a = this->Options.UniformAngle * M_PI / 180.0;
    return FromDirectionSizeAspect(
      { -std::sin(a), std::cos(a) }, this->ConstantSize, this->Options.UniformAspectRatio);
  }

  Metric At(vtkIdType id, const double x[3]) const
  {
    if (this->Options.Mode == 0)
    {
      return this->Uniform();
    }
    if (this->Options.Mode == 1)
    {
      double t[9];
      this->Tensor->GetTuple(id, t);
      Metric m;
      if (this->Tensor->GetNumberOfComponents() == 9)
      {
        for (double v : t)
        {
          if (!std::isfinite(v))
          {
            throw InputError("the tensor at " + PointName(id, x) + " is NaN or infinite");
          }
        }
        const double scale = std::fabs(t[0]) + std::fabs(t[4]) + std::fabs(t[1]);
        if (std::fabs(t[1] - t[3]) > 1e-9 * scale)
        {
          throw InputError("the tensor at " + PointName(id, x) + " is not symmetric");
        }
        m = { t[0], 0.5 * (t[1] + t[3]), t[4] };
      }
      else
      {
        for (int k = 0; k < 6; ++k)
        {
          if (!std::isfinite(t[k]))
          {
            throw InputError("the tensor at " + PointName(id, x) + " is NaN or infinite");
          }
        }
        m = { t[0], t[3], t[1] };
      }
      if (!m.IsSPD())
      {
        throw InputError("the tensor at " + PointName(id, x) + " is not positive definite");
      }
      return m;
    }
    double d[3] = { 0.0, 0.0, 0.0 };
    this->Direction->GetTuple(id, d);
    const double h = this->Size ? this->Size->GetTuple1(id) : this->ConstantSize;
    const double a = this->Aspect ? this->Aspect->GetTuple1(id) : this->Options.UniformAspectRatio;
    if (!std::isfinite(d[0]) || !std::isfinite(d[1]) || !(std::hypot(d[0], d[1]) > 0.0))
    {
      throw InputError("the direction at " + PointName(id, x) + " is zero, NaN or infinite");
    }
    if (!(h > 0.0) || !std::isfinite(h))
    {
      throw InputError("the size at " + PointName(id, x) + " is not positive and finite");
    }
    if (!(a >= 1.0) || !std::isfinite(a))
    {
      throw InputError("the aspect ratio at " + PointName(id, x) + " is below 1 or not finite");
    }
    return FromDirectionSizeAspect({ d[0], d[1] }, h, a);
  }

private:
  const MetricOptions& Options;
  vtkDataArray* Tensor = nullptr;
  vtkDataArray* Direction = nullptr;
  vtkDataArray* Size = nullptr;
  vtkDataArray* Aspect = nullptr;
  double ConstantSize = 1.0;
};

/// Chain undirected edges (vertex pairs) into closed loops; every vertex must have degree 2.
std::vector<std::vector<vtkIdType>> ChainLoops(
  const std::vector<std::pair<vtkIdType, vtkIdType>>& edges, vtkPolyData* pd, const char* what)
{
  std::map<vtkIdType, std::vector<vtkIdType>> adj;
  for (const auto& e : edges)
  {
    adj[e.first].push_back(e.second);
    adj[e.second].push_back(e.first);
  }
  for (const auto& v : adj)
  {
    double x[3];
    pd->GetPoint(v.first, x);
    if (v.second.size() == 1)
    {
      throw InputError(
        std::string("the ") + what + " is open: it ends at " + PointName(v.first, x));
    }
    if (v.second.size() != 2)
    {
      throw InputError(
        std::string("the ") + what + " branches or touches itself at " + PointName(v.first, x));
    }
  }
  std::vector<std::vector<vtkIdType>> loops;
  std::map<vtkIdType, bool> used;
  for (const auto& v : adj)
  {
    if (used[v.first])
    {
      continue;
    }
    std::vector<vtkIdType> loop;
    vtkIdType prev = -1, cur = v.first;
    while (!used[cur])
    {
      used[cur] = true;
      loop.push_back(cur);
      const auto& n = adj[cur];
      const vtkIdType next = (n[0] != prev) ? n[0] : n[1];
      prev = cur;
      cur = next;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

/// Each region's domain (Problem::Regions), from the background mesh's triangles and their
/// labels: the edges in one of its triangles chained into its loops, each segment's neighbour the
/// region of the triangle across it (-1: none, the outer boundary).
void ReadRegions(Problem& pb, const std::vector<std::array<vtkIdType, 3>>& triangles,
  const std::vector<int>& labels, const std::function<Vec2(vtkIdType)>& internalPoint,
  vtkPolyData* pd)
{
  std::map<int, int> index;
  for (int l : labels)
  {
    index.emplace(l, 0);
  }
  for (auto& [label, i] : index)
  {
    i = static_cast<int>(pb.RegionLabels.size());
    pb.RegionLabels.push_back(label);
  }
  // Per edge, the regions of the (at most two) triangles at it.
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<int>> at;
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      at[{ std::min(a, b), std::max(a, b) }].push_back(index[labels[t]]);
    }
  }
  const int count = static_cast<int>(pb.RegionLabels.size());
  std::vector<std::vector<std::pair<vtkIdType, vtkIdType>>> boundary(count);
  for (const auto& [e, rs] : at)
  {
    if (rs.size() == 1 || rs[0] != rs[1])
    {
      for (int r : rs)
      {
        boundary[r].push_back(e);
      }
    }
  }
  for (int r = 0; r < count; ++r)
  {
    const std::string what = "boundary of region " + std::to_string(pb.RegionLabels[r]);
    std::vector<Loop> geometry;
    std::vector<std::vector<int>> neighbours;
    for (const auto& l : ChainLoops(boundary[r], pd, what.c_str()))
    {
      geometry.emplace_back();
      neighbours.emplace_back();
      for (size_t k = 0; k < l.size(); ++k)
      {
        geometry.back().push_back(internalPoint(l[k]));
        const vtkIdType a = l[k], b = l[(k + 1) % l.size()];
        const std::vector<int>& rs = at[{ std::min(a, b), std::max(a, b) }];
        neighbours.back().push_back(rs.size() == 2 ? (rs[0] == r ? rs[1] : rs[0]) : -1);
      }
    }
    try
    {
      pb.Regions.emplace_back(std::move(geometry));
    }
    catch (const InputError& e)
    {
      throw InputError("region " + std::to_string(pb.RegionLabels[r]) + ": " + e.what());
    }
    pb.Regions.back().SetNeighbours(std::move(neighbours));
  }
}
}

std::vector<Metric> ReadPointMetrics(vtkDataSet* input, const MetricOptions& options)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    throw InputError("the input has no points");
  }
  if (!(options.SizeScale > 0.0) || !std::isfinite(options.SizeScale))
  {
    throw InputError("the size scale must be positive");
  }
  double b[6];
  input->GetBounds(b);
  double diag = std::hypot(b[1] - b[0], b[3] - b[2]);
  const bool needsConstantSize =
    options.Mode == 0 || (options.Mode == 2 && IsNoArray(options.SizeArray));
  if (!(diag > 0.0 && std::isfinite(diag)))
  {
    if (needsConstantSize && options.UniformSize <= 0.0)
    {
      throw InputError("the automatic size needs an input of non-zero extent in the XY plane");
    }
    diag = 1.0; // unused
  }
  const MetricReader reader(input, options, diag);
  const double scale = 1.0 / (options.SizeScale * options.SizeScale);
  std::vector<Metric> out(static_cast<size_t>(input->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    out[i] = reader.At(i, x) * scale;
  }
  return out;
}

void MetricToTensor9(const Metric& m, double t[9])
{
  const double mean = 0.5 * (m.xx + m.yy);
  const double zz = mean + std::hypot(0.5 * (m.xx - m.yy), m.xy); // no overflow at sizes 1e-100
  const double tuple[9] = { m.xx, m.xy, 0.0, m.xy, m.yy, 0.0, 0.0, 0.0, zz };
  std::copy(tuple, tuple + 9, t);
}

MetricOptions MakeMetricOptions(int mode, const char* tensorArray, const char* directionArray,
  const char* sizeArray, const char* aspectRatioArray, double uniformSize,
  double uniformAspectRatio, double uniformAngle, double sizeScale)
{
  MetricOptions mo;
  mo.Mode = mode;
  mo.TensorArray = FromProperty(tensorArray);
  mo.DirectionArray = FromProperty(directionArray);
  mo.SizeArray = FromProperty(sizeArray);
  mo.AspectRatioArray = FromProperty(aspectRatioArray);
  mo.UniformSize = uniformSize;
  mo.UniformAspectRatio = uniformAspectRatio;
  mo.UniformAngle = uniformAngle;
  mo.SizeScale = sizeScale;
  return mo;
}

void PrintMetricOptions(std::ostream& os, vtkIndent indent, const MetricOptions& o)
{
  os << indent << "MetricMode: " << o.Mode << "\n";
  os << indent << "TensorArray: " << o.TensorArray << "\n";
  os << indent << "DirectionArray: " << o.DirectionArray << "\n";
  os << indent << "SizeArray: " << o.SizeArray << "\n";
  os << indent << "AspectRatioArray: " << o.AspectRatioArray << "\n";
  os << indent << "UniformSize: " << o.UniformSize << "\n";
  os << indent << "UniformAspectRatio: " << o.UniformAspectRatio << "\n";
  os << indent << "UniformAngle: " << o.UniformAngle << "\n";
  os << indent << "SizeScale: " << o.SizeScale << "\n";
}

bool IsNoArray(const std::string& name)
{
  return name.empty() || name == "None" || name == "(none)" || name == "(constant)";
}

Problem ReadProblem(vtkPolyData* pd, const MetricOptions& options)
{
  if (!pd || pd->GetNumberOfPoints() == 0 || pd->GetNumberOfCells() == 0)
  {
    throw InputError("the input is empty");
  }
  if (!(options.SizeScale > 0.0) || !std::isfinite(options.SizeScale))
  {
    throw InputError("the size scale must be positive");
  }
  const vtkIdType np = pd->GetNumberOfPoints();
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  for (vtkIdType i = 0; i < np; ++i)
  {
    double x[3];
    pd->GetPoint(i, x);
    for (int k = 0; k < 3; ++k)
    {
      if (!std::isfinite(x[k]))
      {
        throw InputError("the input has a NaN or infinite coordinate at " + PointName(i, x));
      }
      lo[k] = std::min(lo[k], x[k]);
      hi[k] = std::max(hi[k], x[k]);
    }
  }
  Problem pb;
  const double diag = std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
  if (!(diag > 0.0))
  {
    throw InputError("the domain has zero area (all points coincide in the XY plane)");
  }
  CheckPlanar(lo[2], hi[2], diag);
  pb.Origin = { 0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]) };
  pb.Scale = diag;
  pb.Z = 0.5 * (lo[2] + hi[2]);

  const MetricReader reader(pd, options, diag);
  // World metric at final size, to internal units and the size scale: M' = M * scale^2 / s^2.
  const double toInternal = diag * diag / (options.SizeScale * options.SizeScale);
  // A tensor valid as given can leave double precision's range once scaled to the domain (a size
  // of 1e300 on a unit square underflows to a zero tensor; aqmesh's fuzzed options): an error, not
  // a packing of a zero metric.
  auto inRange = [&](const Metric& m, const std::string& where)
  {
    if (!m.IsSPD())
    {
      throw InputError("the metric " + where +
        " leaves double precision's range once scaled to the domain (its sizes are too large or "
        "too small for the domain's extent)");
    }
    return m;
  };
  auto internalMetric = [&](vtkIdType id)
  {
    double x[3];
    pd->GetPoint(id, x);
    return inRange(reader.At(id, x) * toInternal, "at " + PointName(id, x));
  };
  auto internalPoint = [&](vtkIdType id)
  {
    double x[3];
    pd->GetPoint(id, x);
    return pb.ToInternal({ x[0], x[1] });
  };

  // Merge points with equal coordinates, so that loops closed by a duplicate point chain up.
  std::vector<vtkIdType> canon(np);
  {
    std::map<std::pair<double, double>, vtkIdType> seen;
    for (vtkIdType i = 0; i < np; ++i)
    {
      double x[3];
      pd->GetPoint(i, x);
      canon[i] = seen.emplace(std::make_pair(x[0], x[1]), i).first->second;
    }
  }

  // (a) Polygonal cells: a background mesh; with regions, each triangle's label.
  std::vector<std::array<vtkIdType, 3>> triangles;
  std::vector<int> labels;
  const bool regions = !options.RegionArray.empty();
  vtkDataArray* regionArray = nullptr;
  if (regions)
  {
    regionArray = pd->GetCellData()->GetArray(options.RegionArray.c_str());
    if (!regionArray)
    {
      throw InputError("the input has no cell array \"" + options.RegionArray + "\" (the regions)");
    }
    if (regionArray->GetNumberOfComponents() != 1)
    {
      throw InputError("the region array \"" + options.RegionArray + "\" has " +
        std::to_string(regionArray->GetNumberOfComponents()) + " components; it needs one");
    }
  }
  auto labelOf = [&](vtkIdType cell)
  {
    const double v = regionArray->GetTuple1(cell);
    if (!std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 1e9)
    {
      throw InputError("the region array \"" + options.RegionArray + "\" holds " +
        std::to_string(v) + " at cell " + std::to_string(cell) + ", not a whole number");
    }
    return static_cast<int>(v);
  };
  {
    // Cell ids of the polygons and strips: after the vertices and lines.
    vtkIdType cellId = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
    auto label = [&]()
    {
      if (regions)
      {
        labels.resize(triangles.size(), labelOf(cellId));
      }
      ++cellId;
    };
    vtkNew<vtkIdList> tri;
    vtkNew<vtkPolygon> polygon;
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0;
    vtkCellArray* polys = pd->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    {
      if (n < 3)
      {
        throw InputError("a polygon of the input has fewer than 3 points");
      }
      if (n == 3)
      {
        triangles.push_back({ canon[ids[0]], canon[ids[1]], canon[ids[2]] });
        label();
        continue;
      }
      polygon->Initialize(n, ids, pd->GetPoints());
      if (!polygon->Triangulate(tri) || tri->GetNumberOfIds() != 3 * (n - 2))
      {
        throw InputError(
          "a polygon of the input cannot be triangulated (degenerate or self-intersecting)");
      }
      for (vtkIdType k = 0; k < tri->GetNumberOfIds(); k += 3)
      {
        triangles.push_back({ canon[ids[tri->GetId(k)]], canon[ids[tri->GetId(k + 1)]],
          canon[ids[tri->GetId(k + 2)]] });
      }
      label();
    }
    vtkCellArray* strips = pd->GetStrips();
    for (strips->InitTraversal(); strips->GetNextCell(n, ids);)
    {
      for (vtkIdType k = 0; k + 2 < n; ++k)
      {
        triangles.push_back({ canon[ids[k]], canon[ids[k + 1]], canon[ids[k + 2]] });
      }
      label();
    }
  }
  if (regions && triangles.empty())
  {
    throw InputError(
      "regions (the cell array \"" + options.RegionArray + "\") need a domain of polygonal cells");
  }

  std::vector<std::vector<vtkIdType>> loops;
  if (!triangles.empty())
  {
    // A triangle with a repeated point (merged coordinates, a strip's restart) has no area, and its
    // remaining edge would count twice.
    {
      size_t kept = 0;
      for (size_t i = 0; i < triangles.size(); ++i)
      {
        const auto& t = triangles[i];
        if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
        {
          if (regions)
          {
            labels[kept] = labels[i];
          }
          triangles[kept++] = t;
        }
      }
      triangles.resize(kept);
      labels.resize(regions ? kept : 0);
    }
    if (triangles.empty())
    {
      throw InputError("every polygon of the input is degenerate (repeated points)");
    }
    // Per edge, the cells at it and the side of it on which the first two lie (+1, -1; 0 when
    // the triangle is flat to 1e-12 of the edge's length: vtkPolygon's ear cutting rounds).
    struct EdgeUse
    {
      int Count = 0;
      int Side[2] = { 0, 0 };
    };
    std::map<std::pair<vtkIdType, vtkIdType>, EdgeUse> edges;
    auto xy = [&](vtkIdType id)
    {
      double x[3];
      pd->GetPoint(id, x);
      return Vec2{ x[0], x[1] };
    };
    for (const auto& t : triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = t[k], b = t[(k + 1) % 3];
        const std::pair<vtkIdType, vtkIdType> e{ std::min(a, b), std::max(a, b) };
        const Vec2 p = xy(e.first), q = xy(e.second), c = xy(t[(k + 2) % 3]);
        const double l2 = Dot(q - p, q - p);
        const int side = std::fabs(Cross(q - p, c - p)) <= 1e-12 * l2 ? 0 : Orient2D(p, q, c);
        EdgeUse& use = edges[e];
        if (use.Count < 2)
        {
          use.Side[use.Count] = side;
        }
        ++use.Count;
      }
    }
    auto edgeName = [&](const std::pair<vtkIdType, vtkIdType>& e)
    {
      double x[3], y[3];
      pd->GetPoint(e.first, x);
      pd->GetPoint(e.second, y);
      return "the edge from " + PointName(e.first, x) + " to " + PointName(e.second, y);
    };
    std::vector<std::pair<vtkIdType, vtkIdType>> boundary;
    for (const auto& e : edges)
    {
      if (e.second.Count > 2)
      {
        double x[3];
        pd->GetPoint(e.first.first, x);
        throw InputError("the polygonal cells are non-manifold: an edge at " +
          PointName(e.first.first, x) + " is shared by " + std::to_string(e.second.Count) +
          " cells");
      }
      if (e.second.Count == 1)
      {
        boundary.push_back(e.first);
      }
    }
    // Two cells at an edge lie on either side of it, whatever their orientations; on the same
    // side they overlap, and the metric there has two values (a background mesh folded by a point
    // moved across its neighbours' edges, TestFuzzInputs).
    for (const auto& e : edges)
    {
      if (e.second.Count == 2 && e.second.Side[0] != 0 && e.second.Side[0] == e.second.Side[1])
      {
        throw InputError("the polygonal cells fold over at " + edgeName(e.first) +
          ": the two cells at it lie on the same side of it and overlap");
      }
    }
    loops = ChainLoops(boundary, pd, "boundary of the polygonal cells");
    if (regions)
    {
      ReadRegions(pb, triangles, labels, internalPoint, pd);
    }
  }
  else
  {
    // (b) Closed polylines.
    std::vector<std::pair<vtkIdType, vtkIdType>> edges;
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0;
    vtkCellArray* lines = pd->GetLines();
    for (lines->InitTraversal(); lines->GetNextCell(n, ids);)
    {
      for (vtkIdType k = 0; k + 1 < n; ++k)
      {
        if (canon[ids[k]] != canon[ids[k + 1]])
        {
          edges.emplace_back(canon[ids[k]], canon[ids[k + 1]]);
        }
      }
    }
    if (edges.empty())
    {
      throw InputError("the input has no 2D cells and no closed loops of lines");
    }
    // A segment given twice would make a false loop of two points.
    std::map<std::pair<vtkIdType, vtkIdType>, int> seen;
    for (const auto& e : edges)
    {
      if (++seen[{ std::min(e.first, e.second), std::max(e.first, e.second) }] > 1)
      {
        double x[3];
        pd->GetPoint(e.first, x);
        throw InputError("a boundary segment is given twice, at " + PointName(e.first, x));
      }
    }
    loops = ChainLoops(edges, pd, "boundary polyline");
  }

  std::vector<Loop> geometry;
  for (const auto& l : loops)
  {
    Loop g;
    for (vtkIdType id : l)
    {
      g.push_back(internalPoint(id));
    }
    geometry.push_back(std::move(g));
  }
  pb.Dom.reset(new Domain(std::move(geometry)));
  if (!options.PeriodicTranslations.empty() || !options.PeriodicRotations.empty())
  {
    // The motions in the core's coordinates x = (X - Origin) / Scale: X -> R (X - c) + c + t
    // is x -> R x + (R (Origin - c) + c + t - Origin) / Scale.
    std::vector<Motion> motions;
    std::vector<std::string> names;
    auto add = [&](double degrees, Vec2 c, Vec2 t, const std::string& name)
    {
      Motion m;
      m.C = std::cos(degrees * M_PI / 180.0);
      m.S = std::sin(degrees * M_PI / 180.0);
      // Whole quarter turns exactly.
      for (double* v : { &m.C, &m.S })
      {
        *v = std::fabs(*v) < 1e-15
          ? 0.0
          : (std::fabs(std::fabs(*v) - 1.0) < 1e-15 ? std::copysign(1.0, *v) : *v);
      }
      const Vec2 d = pb.Origin - c;
      const Vec2 rd{ m.C * d.x - m.S * d.y, m.S * d.x + m.C * d.y };
      m.T = degrees == 0.0 ? (1.0 / pb.Scale) * t : (1.0 / pb.Scale) * (rd + c + t - pb.Origin);
      motions.push_back(m);
      names.push_back(name);
    };
    for (const Vec2 t : options.PeriodicTranslations)
    {
      std::ostringstream name;
      name << "translation (" << t.x << ", " << t.y << ")";
      add(0.0, pb.Origin, t, name.str());
    }
    for (const auto& r : options.PeriodicRotations)
    {
      std::ostringstream name;
      name << "rotation by " << r[2] << " degrees about (" << r[0] << ", " << r[1] << ")";
      add(r[2], { r[0], r[1] }, { 0.0, 0.0 }, name.str());
    }
    auto toWorld = [&](Vec2 p) { return pb.ToWorld(p); };
    pb.Dom->SetPeriodic(FindPeriodicChains(*pb.Dom, motions, options.FeatureAngle, names, toWorld));
    // With regions, each region's share of them (the whole domain's pair the mesh's points).
    std::vector<PeriodicSet> sets =
      RegionPeriodicSets(pb.Regions, *pb.Dom, options.FeatureAngle, toWorld);
    for (size_t r = 0; r < pb.Regions.size(); ++r)
    {
      pb.Regions[r].SetPeriodic(std::move(sets[r]));
    }
  }

  // The metric field.
  if (reader.IsUniform())
  {
    pb.Field.reset(new UniformMetricField(inRange(reader.Uniform() * toInternal, "(uniform)")));
  }
  else if (!triangles.empty())
  {
    std::vector<Vec2> pts(np);
    std::vector<Metric> ms(np);
    std::vector<char> used(np, 0);
    for (const auto& t : triangles)
    {
      for (vtkIdType v : t)
      {
        used[v] = 1;
      }
    }
    for (vtkIdType i = 0; i < np; ++i)
    {
      pts[i] = internalPoint(i);
      ms[i] = used[i] ? internalMetric(i) : Metric{};
    }
    std::vector<std::array<int, 3>> tris;
    for (const auto& t : triangles)
    {
      tris.push_back({ int(t[0]), int(t[1]), int(t[2]) });
    }
    pb.Field.reset(new MeshMetricField(std::move(pts), std::move(tris), ms));
  }
  else
  {
    std::vector<Vec2> pts;
    std::vector<Metric> ms;
    std::vector<char> used(np, 0);
    for (const auto& l : loops)
    {
      for (vtkIdType id : l)
      {
        used[id] = 1;
      }
    }
    const vtkIdType* ids = nullptr;
    vtkIdType n = 0;
    vtkCellArray* verts = pd->GetVerts();
    for (verts->InitTraversal(); verts->GetNextCell(n, ids);)
    {
      for (vtkIdType k = 0; k < n; ++k)
      {
        used[ids[k]] = 1;
      }
    }
    if (!options.InterpolateScattered)
    {
      for (vtkIdType i = 0; i < np; ++i)
      {
        if (used[i])
        {
          pts.push_back(internalPoint(i));
          ms.push_back(internalMetric(i));
        }
      }
      pb.Field.reset(new GridMetricField(pb.Dom->GetLo(), pb.Dom->GetHi(), pts, ms));
    }
    else
    {
      // The loops' points, then the vertex cells' (skipping one at a point already taken or on
      // the boundary, where the triangulation could not keep the boundary's segments), joined by
      // the Delaunay triangulation constrained by the loops: the metric interpolated linearly (in
      // log space) over it, each data point's tensor exact.
      std::vector<int> index(np, -1);
      std::map<std::pair<double, double>, int> at;
      auto add = [&](vtkIdType id)
      {
        const Vec2 p = internalPoint(id);
        const auto key = std::make_pair(p.x, p.y);
        const auto found = at.find(key);
        if (found != at.end())
        {
          return found->second;
        }
        at[key] = static_cast<int>(pts.size());
        pts.push_back(p);
        ms.push_back(internalMetric(id));
        return static_cast<int>(pts.size()) - 1;
      };
      std::vector<std::array<int, 2>> segments;
      for (const auto& l : loops)
      {
        for (size_t k = 0; k < l.size(); ++k)
        {
          index[l[k]] = add(l[k]);
        }
        for (size_t k = 0; k < l.size(); ++k)
        {
          const int a = index[l[k]], b = index[l[(k + 1) % l.size()]];
          if (a != b)
          {
            segments.push_back({ a, b });
          }
        }
      }
      // (Only the raster's cells near the point are searched: a point with no segment that near
      // is kept without scanning the whole boundary.)
      const double tol = 1e-9 * Norm(pb.Dom->GetHi() - pb.Dom->GetLo());
      for (vtkIdType i = 0; i < np; ++i)
      {
        if (used[i] && index[i] < 0 &&
          pb.Dom->Nearest(internalPoint(i), 10.0 * tol, false).Distance > tol)
        {
          index[i] = add(i);
        }
      }
      Triangulation tri(pts, segments);
      std::vector<std::array<int, 3>> tris;
      for (const auto& t : tri.Triangles())
      {
        tris.push_back(t.V);
      }
      pb.Field.reset(new MeshMetricField(std::move(pts), std::move(tris), ms));
    }
  }
  pb.MetricTurn = MeasureMetricTurn(*pb.Dom, *pb.Field);
  CurvatureLimitOptions limit;
  limit.SagittaRatio = options.SagittaRatio;
  limit.FeatureAngle = options.FeatureAngle;
  pb.Field = LimitBoundaryCurvature(*pb.Dom, std::move(pb.Field), limit, &pb.CurvatureLimit);
  // Regions: along their interfaces too, from either side (each region's loops; along the outer
  // boundary the field is limited already, and a second limit there changes nothing). One field
  // for all regions, so both sides of an interface read the same limit.
  for (const Domain& region : pb.Regions)
  {
    CurvatureLimitReport report;
    pb.Field = LimitBoundaryCurvature(region, std::move(pb.Field), limit, &report);
    pb.CurvatureLimit.LimitedVertices += report.LimitedVertices;
    pb.CurvatureLimit.SmallestRatio =
      std::min(pb.CurvatureLimit.SmallestRatio, report.SmallestRatio);
  }
  if (options.OrientIsotropic)
  {
    pb.Field = OrientIsotropicRegions(*pb.Dom, std::move(pb.Field), &pb.CrossField);
  }
  return pb;
}

void AddFieldString(vtkDataObject* output, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  output->GetFieldData()->AddArray(a);
}

vtkSmartPointer<vtkPolyData> AsPolyData(vtkDataSet* input)
{
  if (auto* pd = vtkPolyData::SafeDownCast(input))
  {
    return pd;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (!input)
  {
    return out;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    points->SetPoint(i, x);
  }
  out->SetPoints(points);
  out->GetPointData()->ShallowCopy(input->GetPointData());
  vtkNew<vtkCellArray> verts, lines, polys, strips;
  // The input cells of each kind, in the order vtkPolyData numbers its cells (vertices, lines,
  // polygons, strips), for the cell data.
  std::vector<vtkIdType> from[4];
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const int type = input->GetCellType(c);
    input->GetCellPoints(c, ids);
    switch (type)
    {
      case VTK_VERTEX:
      case VTK_POLY_VERTEX:
        verts->InsertNextCell(ids);
        from[0].push_back(c);
        break;
      case VTK_LINE:
      case VTK_POLY_LINE:
        lines->InsertNextCell(ids);
        from[1].push_back(c);
        break;
      case VTK_TRIANGLE:
      case VTK_QUAD:
      case VTK_POLYGON:
        polys->InsertNextCell(ids);
        from[2].push_back(c);
        break;
      case VTK_PIXEL:
      {
        // A pixel's points run in rows (0 1 / 2 3); a quad's around it.
        const vtkIdType q[4] = { ids->GetId(0), ids->GetId(1), ids->GetId(3), ids->GetId(2) };
        polys->InsertNextCell(4, q);
        from[2].push_back(c);
        break;
      }
      case VTK_TRIANGLE_STRIP:
        strips->InsertNextCell(ids);
        from[3].push_back(c);
        break;
      case VTK_EMPTY_CELL:
        break;
      default:
        throw InputError("cell " + std::to_string(c) + " of the input is a " +
          vtkCellTypes::GetClassNameFromTypeId(type) +
          ": the domain takes vertices, lines, polygons and triangle strips");
    }
  }
  out->SetVerts(verts);
  out->SetLines(lines);
  out->SetPolys(polys);
  out->SetStrips(strips);
  vtkCellData* in = input->GetCellData();
  vtkCellData* cd = out->GetCellData();
  cd->CopyAllocate(in, out->GetNumberOfCells());
  vtkIdType next = 0;
  for (const auto& kind : from)
  {
    for (const vtkIdType c : kind)
    {
      cd->CopyData(in, c, next++);
    }
  }
  return out;
}

void AddMetricArrays(vtkDataSet* output, const std::vector<Metric>& metrics,
  const std::string& name, const std::string& ellipseName)
{
  const vtkIdType n = static_cast<vtkIdType>(metrics.size());
  vtkNew<vtkDoubleArray> tensor, ellipse;
  tensor->SetName(name.c_str());
  tensor->SetNumberOfComponents(9);
  tensor->SetNumberOfTuples(n);
  ellipse->SetName(ellipseName.c_str());
  ellipse->SetNumberOfComponents(9);
  ellipse->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double t[9];
    MetricToTensor9(metrics[i], t);
    tensor->SetTypedTuple(i, t);
    const Frame f = Decompose(metrics[i]);
    const Vec2 a = f.e1, b = f.e2;
    const double xx = f.h1 * a.x * a.x + f.h2 * b.x * b.x;
    const double xy = f.h1 * a.x * a.y + f.h2 * b.x * b.y;
    const double yy = f.h1 * a.y * a.y + f.h2 * b.y * b.y;
    const double e[9] = { xx, xy, 0.0, xy, yy, 0.0, 0.0, 0.0, 0.01 * f.h2 };
    ellipse->SetTypedTuple(i, e);
  }
  output->GetPointData()->AddArray(tensor);
  if (!ellipseName.empty())
  {
    output->GetPointData()->AddArray(ellipse);
  }
  output->GetPointData()->SetActiveTensors(name.c_str());
}

std::function<bool(const char*, double)> StageProgress(vtkAlgorithm* algorithm)
{
  return [algorithm](const char* stage, double fraction)
  {
    algorithm->SetProgressText(stage);
    algorithm->UpdateProgress(fraction);
    return !algorithm->GetAbortExecute();
  };
}

SampledField ToSampledField(vtkDataSet* input, const std::vector<std::string>& arrayNames)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    throw InputError("the input has no points");
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  if (numPoints > std::numeric_limits<int>::max())
  {
    throw InputError("too many points (" + std::to_string(numPoints) + ")");
  }
  if (arrayNames.empty())
  {
    throw InputError("no solution array named");
  }
  // Each component of each array is a field.
  std::vector<vtkDataArray*> arrays;
  for (const std::string& name : arrayNames)
  {
    if (!input->GetPointData()->GetArray(name.c_str()) &&
      input->GetPointData()->GetAbstractArray(name.c_str()))
    {
      throw InputError("the solution array '" + name + "' is not numeric");
    }
    vtkDataArray* u = FindPointArray(input, name, "solution");
    if (std::find(arrays.begin(), arrays.end(), u) != arrays.end())
    {
      throw InputError("the solution array '" + name + "' is named twice");
    }
    arrays.push_back(u);
  }
  double b[6];
  input->GetBounds(b);
  for (const double v : b)
  {
    if (!std::isfinite(v))
    {
      throw InputError("the input has a NaN or infinite coordinate");
    }
  }
  const double diag = std::hypot(b[1] - b[0], b[3] - b[2]);
  CheckPlanar(b[4], b[5], diag);
  const Vec2 centre{ 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]) };
  SampledField f;
  f.X.resize(numPoints);
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    f.X[i] = Vec2{ x[0], x[1] } - centre;
  }
  for (size_t a = 0; a < arrays.size(); ++a)
  {
    vtkDataArray* u = arrays[a];
    for (int c = 0; c < u->GetNumberOfComponents(); ++c)
    {
      f.Labels.push_back(u->GetNumberOfComponents() == 1
          ? arrayNames[a]
          : arrayNames[a] + "[" + std::to_string(c) + "]");
      f.Array.push_back(static_cast<int>(a));
      f.Resolution.push_back(u->GetDataType() == VTK_FLOAT
          ? static_cast<double>(std::numeric_limits<float>::epsilon())
          : std::numeric_limits<double>::epsilon());
      std::vector<double>& values = f.U.empty() ? f.U : f.Others.emplace_back();
      values.resize(numPoints);
      for (vtkIdType i = 0; i < numPoints; ++i)
      {
        values[i] = u->GetComponent(i, c);
      }
    }
  }
  vtkNew<vtkIdList> ids;
  vtkNew<vtkPoints> points;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const int type = input->GetCellType(c);
    if (type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON)
    {
      // Loops as they are (the core fans them).
      input->GetCellPoints(c, ids);
      std::vector<int> loop(static_cast<size_t>(ids->GetNumberOfIds()));
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        loop[k] = static_cast<int>(ids->GetId(k));
      }
      f.Cells.push_back(std::move(loop));
      continue;
    }
    vtkCell* cell = input->GetCell(c);
    if (cell->GetCellDimension() != 2)
    {
      continue;
    }
    // Pixels, strips, higher-order cells: their triangles.
    cell->Triangulate(0, ids, points);
    for (vtkIdType k = 0; k + 2 < ids->GetNumberOfIds(); k += 3)
    {
      f.Cells.push_back({ static_cast<int>(ids->GetId(k)), static_cast<int>(ids->GetId(k + 1)),
        static_cast<int>(ids->GetId(k + 2)) });
    }
  }
  if (f.Cells.empty())
  {
    throw InputError("the input has no 2D cells: the Hessian needs the mesh the solution is on");
  }
  return f;
}

PlanarCellMesh ToPlanarCellMesh(vtkDataSet* input)
{
  const vtkIdType numPoints = input->GetNumberOfPoints();
  if (numPoints > std::numeric_limits<int>::max())
  {
    throw InputError("too many points for the writer (" + std::to_string(numPoints) + ")");
  }
  PlanarCellMesh mesh;
  mesh.Points.resize(static_cast<size_t>(numPoints));
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    input->GetPoint(i, mesh.Points[static_cast<size_t>(i)].data());
  }
  const vtkIdType numCells = input->GetNumberOfCells();
  mesh.Cells.resize(static_cast<size_t>(numCells));
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    const int type = input->GetCellType(c);
    input->GetCellPoints(c, ids);
    const vtkIdType n = ids->GetNumberOfIds();
    const bool quadratic = type == VTK_QUADRATIC_QUAD || type == VTK_BIQUADRATIC_QUAD;
    const bool supported = type == VTK_TRIANGLE || type == VTK_QUAD || quadratic ||
      (type == VTK_POLYGON && (n == 3 || n == 4));
    if (!supported)
    {
      throw InputError("cell " + std::to_string(c) + " is a " +
        vtkCellTypes::GetClassNameFromTypeId(type) +
        (type == VTK_POLYGON ? " of " + std::to_string(n) + " points" : std::string()) +
        "; Gmsh output takes triangles and quads (VTK_TRIANGLE, VTK_QUAD, VTK_POLYGON of 3 or 4 "
        "points) or second-order quads (VTK_QUADRATIC_QUAD, VTK_BIQUADRATIC_QUAD) only");
    }
    if (c > 0 && quadratic != !mesh.SecondOrder.empty())
    {
      throw InputError("cell " + std::to_string(c) + " is a " +
        vtkCellTypes::GetClassNameFromTypeId(type) +
        " and cell 0 is not of its order; Gmsh output takes linear or second-order cells, not "
        "both");
    }
    auto& cell = mesh.Cells[static_cast<size_t>(c)];
    cell = { -1, -1, -1, -1 };
    for (vtkIdType k = 0; k < std::min<vtkIdType>(n, 4); ++k)
    {
      cell[k] = static_cast<int>(ids->GetId(k));
    }
    if (quadratic)
    {
      std::array<int, 5> extra = { -1, -1, -1, -1, -1 };
      for (vtkIdType k = 4; k < n; ++k)
      {
        extra[k - 4] = static_cast<int>(ids->GetId(k));
      }
      mesh.SecondOrder.push_back(extra);
    }
  }
  // Boundary curves, where the mesh says them (vtkAnisotropicQuadMesher's point array).
  if (vtkDataArray* curves = input->GetPointData()->GetArray("BoundaryCurve"))
  {
    if (curves->GetNumberOfComponents() != 1 || curves->GetNumberOfTuples() != numPoints)
    {
      throw InputError("the BoundaryCurve point array has " +
        std::to_string(curves->GetNumberOfComponents()) + " components and " +
        std::to_string(curves->GetNumberOfTuples()) + " values, not 1 per point");
    }
    mesh.BoundaryCurve.resize(mesh.Points.size());
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      const double v = curves->GetTuple1(i);
      if (!(v >= 0.0 && v <= std::numeric_limits<int>::max()) || v != std::floor(v))
      {
        throw InputError("the BoundaryCurve point array is " + std::to_string(v) + " at point " +
          std::to_string(i) + ", not a whole number >= 0");
      }
      mesh.BoundaryCurve[static_cast<size_t>(i)] = static_cast<int>(v);
    }
  }
  // Regions, where the mesh has them (vtkAnisotropicQuadMesher's cell array).
  if (vtkDataArray* regions = input->GetCellData()->GetArray("Region"))
  {
    if (regions->GetNumberOfComponents() != 1 ||
      regions->GetNumberOfTuples() != static_cast<vtkIdType>(mesh.Cells.size()))
    {
      throw InputError("the Region cell array has " +
        std::to_string(regions->GetNumberOfComponents()) + " components and " +
        std::to_string(regions->GetNumberOfTuples()) + " values, not 1 per cell");
    }
    for (vtkIdType c = 0; c < static_cast<vtkIdType>(mesh.Cells.size()); ++c)
    {
      const double v = regions->GetTuple1(c);
      if (!(std::fabs(v) <= 1e9) || v != std::floor(v))
      {
        throw InputError("the Region cell array is " + std::to_string(v) + " at cell " +
          std::to_string(c) + ", not a whole number");
      }
      mesh.Region.push_back(static_cast<int>(v));
    }
  }
  // Periodic sources, where the mesh has them (vtkAnisotropicQuadMesher's point array); the
  // writer checks the indices.
  if (vtkDataArray* sources = input->GetPointData()->GetArray("PeriodicSource"))
  {
    if (sources->GetNumberOfComponents() != 1 || sources->GetNumberOfTuples() != numPoints)
    {
      throw InputError("the PeriodicSource point array has " +
        std::to_string(sources->GetNumberOfComponents()) + " components and " +
        std::to_string(sources->GetNumberOfTuples()) + " values, not 1 per point");
    }
    for (vtkIdType i = 0; i < numPoints; ++i)
    {
      const double v = sources->GetTuple1(i);
      if (!(v >= -1.0 && v < static_cast<double>(numPoints)) || v != std::floor(v))
      {
        throw InputError("the PeriodicSource point array is " + std::to_string(v) + " at point " +
          std::to_string(i) + ", not -1 nor a point index");
      }
      mesh.PeriodicSource.push_back(static_cast<int>(v));
    }
  }
  return mesh;
}
}
