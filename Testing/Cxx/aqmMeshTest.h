// Small checks on the core's meshes (aqm::MixedMesh) shared by the C++ tests of the conversion's
// clean-ups: the area covered and the strict convexity of every quad.
#ifndef aqmMeshTest_h
#define aqmMeshTest_h

#include "Core/aqmPredicates.h"
#include "Core/aqmQuadConversion.h"

namespace aqmtest
{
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
}

#endif
