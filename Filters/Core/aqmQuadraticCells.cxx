#include "aqmQuadraticCells.h"

#include "aqmEdgeKey.h"
#include "aqmError.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace aqm
{
namespace
{
/// Per loop of the domain, computed once: its arc lengths, and whether the domain is on its left.
struct LoopArcs
{
  std::vector<LoopArc> Arcs;
  std::vector<char> Forward;
  explicit LoopArcs(const Domain& domain)
  {
    for (size_t l = 0; l < domain.GetLoops().size(); ++l)
    {
      this->Arcs.emplace_back(domain.GetLoops()[l]);
      this->Forward.push_back(domain.DomainOnLeft(static_cast<int>(l)));
    }
  }
};

/// The point of the boundary half way along it from a to b (both on it), in the direction with
/// the domain on the left; the chord's midpoint where a and b are not on one loop within `tol`.
Vec2 BoundaryHalfway(const Domain& domain, const LoopArcs& arcs, Vec2 a, Vec2 b, double tol)
{
  const Domain::BoundaryPoint pa = domain.Nearest(a, tol), pb = domain.Nearest(b, tol);
  if (!(pa.Distance <= tol && pb.Distance <= tol) || pa.Loop != pb.Loop)
  {
    return 0.5 * (a + b);
  }
  const LoopArc& along = arcs.Arcs[pa.Loop];
  const double sa = along.At(pa.Index, pa.T), sb = along.At(pb.Index, pb.T);
  const bool forward = arcs.Forward[pa.Loop];
  double d = forward ? sb - sa : sa - sb;
  d = d <= 0.0 ? d + along.Length() : d;
  return along.Point(sa + (forward ? 0.5 : -0.5) * d);
}

/// 1D quadratic Lagrange basis on {-1, 0, 1} and its derivative.
double Lagrange(int node, double t)
{
  return node < 0 ? 0.5 * t * (t - 1.0) : (node == 0 ? 1.0 - t * t : 0.5 * t * (t + 1.0));
}
double LagrangeSlope(int node, double t)
{
  return node < 0 ? t - 0.5 : (node == 0 ? -2.0 * t : t + 0.5);
}
}

double QuadraticJacobian(
  const std::vector<Vec2>& points, const std::array<int, 9>& ids, double xi, double eta)
{
  // Reference positions of the nodes in VTK's order.
  static const int X[9] = { -1, 1, 1, -1, 0, 1, 0, -1, 0 };
  static const int Y[9] = { -1, -1, 1, 1, -1, 0, 1, 0, 0 };
  Vec2 dXi, dEta;
  for (int i = 0; i < 9; ++i)
  {
    double nXi = 0.0, nEta = 0.0;
    if (ids[8] >= 0)
    {
      // Biquadratic (Lagrange) basis.
      nXi = LagrangeSlope(X[i], xi) * Lagrange(Y[i], eta);
      nEta = Lagrange(X[i], xi) * LagrangeSlope(Y[i], eta);
    }
    else if (i < 4)
    {
      // Serendipity corners.
      nXi = 0.25 * X[i] * (1.0 + eta * Y[i]) * (2.0 * xi * X[i] + eta * Y[i]);
      nEta = 0.25 * Y[i] * (1.0 + xi * X[i]) * (xi * X[i] + 2.0 * eta * Y[i]);
    }
    else if (i < 8 && X[i] == 0)
    {
      nXi = -xi * (1.0 + eta * Y[i]);
      nEta = 0.5 * Y[i] * (1.0 - xi * xi);
    }
    else if (i < 8)
    {
      nXi = 0.5 * X[i] * (1.0 - eta * eta);
      nEta = -eta * (1.0 + xi * X[i]);
    }
    else
    {
      continue;
    }
    dXi = dXi + nXi * points[ids[i]];
    dEta = dEta + nEta * points[ids[i]];
  }
  return Cross(dXi, dEta);
}

QuadraticQuads MakeQuadraticQuads(const MixedMesh& mesh, const Domain& domain, bool centres,
  const std::vector<Domain>* regions, const std::vector<int>* quadRegion)
{
  if (!mesh.Triangles.empty())
  {
    throw InputError("quadratic cells are made from the all-quad mesh only (the mesh has " +
      std::to_string(mesh.Triangles.size()) + " triangles)");
  }
  const double tol = 1e-9 * Norm(domain.GetHi() - domain.GetLo());
  const LoopArcs arcs(domain);
  std::vector<LoopArcs> regionArcs;
  for (size_t r = 0; regions && quadRegion && r < regions->size(); ++r)
  {
    regionArcs.emplace_back((*regions)[r]);
  }
  QuadraticQuads out;
  out.Points = mesh.Points;
  // Every edge once, with its uses: the boundary edges are used once, as their quad runs.
  struct Use
  {
    std::uint64_t Key;
    int From, To, Quad, Side;
  };
  std::vector<Use> uses;
  uses.reserve(4 * mesh.Quads.size());
  for (size_t q = 0; q < mesh.Quads.size(); ++q)
  {
    for (int k = 0; k < 4; ++k)
    {
      const int a = mesh.Quads[q][k], b = mesh.Quads[q][(k + 1) % 4];
      uses.push_back({ EdgeKey(a, b), a, b, static_cast<int>(q), k });
    }
  }
  std::sort(uses.begin(), uses.end(),
    [](const Use& u, const Use& v)
    { return u.Key < v.Key || (!(v.Key < u.Key) && u.Quad < v.Quad); });
  out.Quads.resize(mesh.Quads.size());
  for (size_t q = 0; q < mesh.Quads.size(); ++q)
  {
    for (int k = 0; k < 4; ++k)
    {
      out.Quads[q][k] = mesh.Quads[q][k];
    }
    out.Quads[q][8] = -1;
  }
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i + 1;
    while (j < uses.size() && !(uses[i].Key < uses[j].Key))
    {
      ++j;
    }
    const Use& u = uses[i];
    const bool boundary = j - i == 1;
    const Vec2 a = mesh.Points[u.From], b = mesh.Points[u.To];
    const int node = static_cast<int>(out.Points.size());
    Vec2 x = boundary ? BoundaryHalfway(domain, arcs, a, b, tol) : 0.5 * (a + b);
    if (j - i == 2 && !regionArcs.empty())
    {
      // An interface: half way along it, as the lower region's quad runs along the edge.
      const int ru = (*quadRegion)[u.Quad], rv = (*quadRegion)[uses[i + 1].Quad];
      const Use& lower = ru <= rv ? u : uses[i + 1];
      if (ru != rv)
      {
        const int r = std::min(ru, rv);
        x = BoundaryHalfway(
          (*regions)[r], regionArcs[r], mesh.Points[lower.From], mesh.Points[lower.To], tol);
      }
    }
    out.Points.push_back(x);
    out.NewNodes.emplace_back(u.From, u.To);
    out.OnBoundary.push_back(boundary);
    for (size_t k = i; k < j; ++k)
    {
      out.Quads[uses[k].Quad][4 + uses[k].Side] = node;
    }
    i = j;
  }
  if (centres)
  {
    for (size_t q = 0; q < out.Quads.size(); ++q)
    {
      auto& ids = out.Quads[q];
      Vec2 c;
      for (int k = 0; k < 4; ++k)
      {
        c = c + 0.5 * out.Points[ids[4 + k]] - 0.25 * out.Points[ids[k]];
      }
      ids[8] = static_cast<int>(out.Points.size());
      out.Points.push_back(c);
      out.NewNodes.emplace_back(-1, static_cast<int>(q));
      out.OnBoundary.push_back(0);
    }
  }
  // The fold test, in parallel (each cell's flag is its own; the count is their sum).
  std::vector<char> folded(out.Quads.size(), 0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(out.Quads.size()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType q = begin; q < end; ++q)
      {
        for (int i = 0; i <= 4 && !folded[q]; ++i)
        {
          for (int j = 0; j <= 4 && !folded[q]; ++j)
          {
            folded[q] =
              !(QuadraticJacobian(out.Points, out.Quads[q], -1.0 + 0.5 * i, -1.0 + 0.5 * j) > 0.0);
          }
        }
      }
    });
  out.FoldedCells = static_cast<int>(std::count(folded.begin(), folded.end(), 1));
  return out;
}
}
