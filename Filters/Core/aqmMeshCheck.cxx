#include "aqmMeshCheck.h"

#include "aqmPredicates.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace aqm
{
std::string MeshValidity::Describe() const
{
  std::ostringstream o;
  o << Elements << " elements, " << NotConvex << " not strictly convex, " << NonManifoldEdges
    << " non-manifold edges, " << MisorientedEdges << " misoriented edges, " << BoundaryOffDomain
    << " boundary nodes off the input boundary, " << MissingCorners << " missing corners, area "
    << Area << " for a domain of " << DomainArea;
  if (DomainArea > 0.0)
  {
    o << " (" << SliverArea << " between the boundary edges and the input boundary)";
  }
  return o.str();
}

std::string MeshValidity::Advice() const
{
  if (NotConvexMostlyAtBoundary())
  {
    std::ostringstream o;
    o << NotConvexAtBoundary << " of the " << NotConvex
      << " elements that are not convex are within two rows of the boundary: cells this thin "
         "cannot follow a "
         "curved boundary (over a cell of length L a curve of radius R leaves its chord by "
         "L^2 / (8 R), which must stay well below the cell's height there); shorten the cells "
         "along curved parts of the boundary (a smaller BoundarySagittaRatio, aqmesh "
         "--sagitta-ratio: the metric's limit along curved walls)";
    return o.str();
  }
  return "";
}

MeshValidity CheckMesh(const MixedMesh& mesh, const Domain* domain, double featureAngle,
  std::vector<std::pair<int, int>>* boundaryEdgesOut, const std::vector<char>* interfaceNodes)
{
  MeshValidity v;
  v.DomainArea = domain ? domain->GetArea() : 0.0;
  // Directed edges (a, b), sorted by their undirected key, to count uses in each direction.
  struct Directed
  {
    int Lo, Hi;
    bool Forward; // a < b
  };
  std::vector<Directed> directed;
  directed.reserve(4 * mesh.Quads.size() + 3 * mesh.Triangles.size());
  std::vector<std::pair<const int*, int>> notConvex;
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
      const int p = ids[j], q = ids[(j + 1) % n];
      directed.push_back({ std::min(p, q), std::max(p, q), p < q });
    }
    v.NotConvex += !convex;
    if (!convex)
    {
      notConvex.emplace_back(ids, n);
    }
    v.Area += 0.5 * area;
  };
  // Every cell's node ids and count, quads then triangles.
  auto forEachCell = [&](const auto& visit)
  {
    for (const auto& q : mesh.Quads)
    {
      visit(q.data(), 4);
    }
    for (const auto& t : mesh.Triangles)
    {
      visit(t.data(), 3);
    }
  };
  forEachCell(element);
  std::sort(directed.begin(), directed.end(),
    [](const Directed& x, const Directed& y) { return x.Lo != y.Lo ? x.Lo < y.Lo : x.Hi < y.Hi; });
  std::vector<int> boundaryNodes;
  std::vector<std::pair<int, int>> boundaryEdges; // directed: the mesh on the left
  for (size_t i = 0; i < directed.size();)
  {
    size_t j = i;
    int forward = 0, backward = 0;
    while (
      j < directed.size() && directed[j].Lo == directed[i].Lo && directed[j].Hi == directed[i].Hi)
    {
      (directed[j].Forward ? forward : backward) += 1;
      ++j;
    }
    v.MisorientedEdges += forward > 1 || backward > 1;
    v.NonManifoldEdges += forward + backward > 2;
    if (forward + backward == 1)
    {
      boundaryNodes.push_back(directed[i].Lo);
      boundaryNodes.push_back(directed[i].Hi);
      boundaryEdges.push_back(forward ? std::make_pair(directed[i].Lo, directed[i].Hi)
                                      : std::make_pair(directed[i].Hi, directed[i].Lo));
    }
    i = j;
  }
  if (boundaryEdgesOut)
  {
    *boundaryEdgesOut = boundaryEdges;
  }
  std::sort(boundaryNodes.begin(), boundaryNodes.end());
  boundaryNodes.erase(std::unique(boundaryNodes.begin(), boundaryNodes.end()), boundaryNodes.end());
  // At the boundary: a node in a cell of the first row (one with a node on the boundary); a fold
  // at a curved wall also bends the second row (on the cylinder without the curvature limit, 33
  // of its 64 folded quads, all within 0.01 of the wall of radius 0.5).
  if (!notConvex.empty())
  {
    std::vector<char> firstRow(mesh.Points.size(), 0);
    auto mark = [&](const int* ids, int n)
    {
      if (std::any_of(ids, ids + n,
            [&](int id)
            {
              return std::binary_search(boundaryNodes.begin(), boundaryNodes.end(), id) ||
                (interfaceNodes && (*interfaceNodes)[id]);
            }))
      {
        for (int j = 0; j < n; ++j)
        {
          firstRow[ids[j]] = 1;
        }
      }
    };
    forEachCell(mark);
    for (const auto& [ids, n] : notConvex)
    {
      v.NotConvexAtBoundary += std::any_of(ids, ids + n, [&](int id) { return firstRow[id]; });
    }
  }
  if (!domain)
  {
    return v;
  }
  const double tol = 1e-9 * Norm(domain->GetHi() - domain->GetLo());
  const auto& loops = domain->GetLoops();
  for (int id : boundaryNodes)
  {
    v.BoundaryOffDomain += !(domain->Nearest(mesh.Points[id], tol).Distance <= tol);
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
  // The area: each boundary edge is a chord of the input boundary between its two nodes, which
  // cuts off a sliver where the boundary is curved (a convex part: domain the mesh does not cover;
  // a concave one, a hole's circle: mesh outside the domain). The elements' area plus the slivers'
  // signed areas is the domain's. The sliver runs from a to b along the loop in the direction
  // with the domain on its left (the mesh is on the left of a-b): each loop's stored order has
  // it when the loop is an outer one (even depth) counter-clockwise or a hole clockwise.
  std::vector<char> leftForward(loops.size());
  for (size_t l = 0; l < loops.size(); ++l)
  {
    leftForward[l] = domain->DomainOnLeft(static_cast<int>(l));
  }
  Loop sliver;
  for (const auto& e : boundaryEdges)
  {
    const Vec2 pa = mesh.Points[e.first], pb = mesh.Points[e.second];
    const Domain::BoundaryPoint a = domain->Nearest(pa, tol), b = domain->Nearest(pb, tol);
    if (!(a.Distance <= tol && b.Distance <= tol) || a.Loop != b.Loop)
    {
      v.SliverArea = NAN; // an edge off the boundary or joining two loops: no area to compare
      continue;
    }
    const Loop& loop = loops[a.Loop];
    const int n = static_cast<int>(loop.size());
    // The loop's vertices passed on the way from a to b.
    sliver.assign(1, pa);
    if (leftForward[a.Loop])
    {
      const int passed = (b.Index - a.Index + n) % n + (b.Index == a.Index && b.T < a.T ? n : 0);
      for (int k = 1; k <= passed; ++k)
      {
        sliver.push_back(loop[(a.Index + k) % n]);
      }
    }
    else
    {
      const int passed = (a.Index - b.Index + n) % n + (b.Index == a.Index && b.T > a.T ? n : 0);
      for (int k = 0; k < passed; ++k)
      {
        sliver.push_back(loop[(a.Index - k + n) % n]);
      }
    }
    sliver.push_back(pb);
    v.SliverArea += SignedArea(sliver);
  }
  return v;
}
}
