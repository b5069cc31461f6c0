// Small checks on the core's meshes (aqm::MixedMesh) shared by the C++ tests of the conversion's
// clean-ups: the area covered, the strict convexity of every quad and the boundary nodes.
#ifndef aqmMeshTest_h
#define aqmMeshTest_h

#include "Core/aqmPredicates.h"
#include "Core/aqmQuadConversion.h"

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

namespace aqmtest
{
/// Each edge (smaller node first) and the number of elements it is a side of.
inline std::map<std::pair<int, int>, int> Edges(const aqm::MixedMesh& m)
{
  std::map<std::pair<int, int>, int> edges;
  auto add = [&](const int* v, int n)
  {
    for (int j = 0; j < n; ++j)
    {
      ++edges[{ std::min(v[j], v[(j + 1) % n]), std::max(v[j], v[(j + 1) % n]) }];
    }
  };
  for (const auto& q : m.Quads)
  {
    add(q.data(), 4);
  }
  for (const auto& t : m.Triangles)
  {
    add(t.data(), 3);
  }
  return edges;
}

/// The signed area of the mesh's quads and triangles (positive when all are counter-clockwise).
inline double Area(const aqm::MixedMesh& m)
{
  double a = 0.0;
  auto add = [&](const int* v, int n)
  {
    for (int j = 0; j < n; ++j)
    {
      const aqm::Vec2 p = m.Points[v[j]], q = m.Points[v[(j + 1) % n]];
      a += 0.5 * (p.x * q.y - p.y * q.x);
    }
  };
  for (const auto& q : m.Quads)
  {
    add(q.data(), 4);
  }
  for (const auto& t : m.Triangles)
  {
    add(t.data(), 3);
  }
  return a;
}

/// Whether every quad turns left at each corner (exact orientation).
inline bool StrictlyConvex(const aqm::MixedMesh& m)
{
  for (const auto& q : m.Quads)
  {
    for (int j = 0; j < 4; ++j)
    {
      if (aqm::Orient2D(m.Points[q[(j + 3) % 4]], m.Points[q[j]], m.Points[q[(j + 1) % 4]]) <= 0)
      {
        return false;
      }
    }
  }
  return true;
}

/// Per node, 1 on the boundary of the quads (an end of an edge in one quad only), else 0.
inline std::vector<char> BoundaryNodes(const aqm::MixedMesh& m)
{
  std::vector<std::pair<int, int>> sides;
  for (const auto& q : m.Quads)
  {
    for (int k = 0; k < 4; ++k)
    {
      sides.emplace_back(std::min(q[k], q[(k + 1) % 4]), std::max(q[k], q[(k + 1) % 4]));
    }
  }
  std::sort(sides.begin(), sides.end());
  std::vector<char> boundary(m.Points.size(), 0);
  for (size_t i = 0; i < sides.size(); ++i)
  {
    const bool once =
      (i == 0 || sides[i] != sides[i - 1]) && (i + 1 == sides.size() || sides[i] != sides[i + 1]);
    if (once)
    {
      boundary[sides[i].first] = boundary[sides[i].second] = 1;
    }
  }
  return boundary;
}
}

#endif
