#include "aqmMeshCheck.h"

#include "aqmPredicates.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace aqm
{
namespace
{
double DistanceToSegment(Vec2 p, Vec2 a, Vec2 b)
{
  const Vec2 d = b - a;
  const double l2 = Dot(d, d);
  const double t = l2 > 0.0 ? std::min(1.0, std::max(0.0, Dot(p - a, d) / l2)) : 0.0;
  return Norm(p - (a + t * d));
}
}

std::string MeshValidity::Describe() const
{
  std::ostringstream o;
  o << Elements << " elements, " << NotConvex << " not strictly convex, " << NonManifoldEdges
    << " non-manifold edges, " << MisorientedEdges << " misoriented edges, " << BoundaryOffDomain
    << " boundary nodes off the input boundary, " << MissingCorners << " missing corners, area "
    << Area << " for a domain of " << DomainArea;
  return o.str();
}

MeshValidity CheckMesh(const MixedMesh& mesh, const Domain* domain, double featureAngle)
{
  MeshValidity v;
  v.DomainArea = domain ? domain->GetArea() : 0.0;
  std::map<std::pair<int, int>, int> directed;
  auto element = [&](const int* ids, int n)
  {
    ++v.Elements;
    bool convex = true;
    double area = 0.0;
    for (int j = 0; j < n; ++j)
    {
      const Vec2 a = mesh.Points[ids[(j + n - 1) % n]], b = mesh.Points[ids[j]],
                 c = mesh.Points[ids[(j + 1) % n]];
      convex = convex && Orient2D(a, b, c) > 0;
      area += Cross(mesh.Points[ids[j]], mesh.Points[ids[(j + 1) % n]]);
      ++directed[{ ids[j], ids[(j + 1) % n] }];
    }
    v.NotConvex += !convex;
    v.Area += 0.5 * area;
  };
  for (const auto& q : mesh.Quads)
  {
    element(q.data(), 4);
  }
  for (const auto& t : mesh.Triangles)
  {
    element(t.data(), 3);
  }
  std::vector<int> boundaryNodes;
  for (const auto& e : directed)
  {
    const auto reverse = directed.find({ e.first.second, e.first.first });
    const int back = reverse == directed.end() ? 0 : reverse->second;
    if (e.second > 1)
    {
      ++v.MisorientedEdges;
    }
    if (e.second + back > 2)
    {
      ++v.NonManifoldEdges;
    }
    if (back == 0)
    {
      boundaryNodes.push_back(e.first.first);
      boundaryNodes.push_back(e.first.second);
    }
  }
  std::sort(boundaryNodes.begin(), boundaryNodes.end());
  boundaryNodes.erase(std::unique(boundaryNodes.begin(), boundaryNodes.end()), boundaryNodes.end());
  if (!domain)
  {
    return v;
  }
  const double tol = 1e-9 * Norm(domain->GetHi() - domain->GetLo());
  const auto& loops = domain->GetLoops();
  for (int id : boundaryNodes)
  {
    double d = 1e300;
    for (const Loop& l : loops)
    {
      for (size_t k = 0; k < l.size() && d > tol; ++k)
      {
        d = std::min(d, DistanceToSegment(mesh.Points[id], l[k], l[(k + 1) % l.size()]));
      }
    }
    v.BoundaryOffDomain += d > tol;
  }
  for (size_t l = 0; l < loops.size(); ++l)
  {
    for (int c : domain->Corners(static_cast<int>(l), featureAngle))
    {
      bool found = false;
      for (int id : boundaryNodes)
      {
        found = found || Norm(mesh.Points[id] - loops[l][c]) <= tol;
      }
      v.MissingCorners += !found;
    }
  }
  return v;
}
}
