// Step 5 of the method: connect the nodes by a triangulation constrained by the boundary segments,
// then make it Delaunay in the metric (paper section 4.4).
//
// Combinatorics here, geometry in aqmPredicates (exact orientation and incircle signs):
//  1. incremental Delaunay insertion of the nodes along a Z-order curve (walk to the containing
//     triangle, split it, or the edge the node lies on, restore the empty-circle property by
//     flips);
//  2. recovery of every boundary segment by flipping the edges that cross it (Sloan's method); a
//     segment that meets a node, or that cannot be recovered, stops with an error naming it;
//  3. removal of the triangles outside the domain and in holes (even-odd across the segments);
//  4. Lawson flips with the metric incircle test: the four nodes of an edge's two triangles are
//  mapped
//     by the metric at their barycentre (paper equations 7 to 9) to a space where the metric is the
//     identity, and the ordinary incircle test decides; flips are only done where the quadrilateral
//     is strictly convex, so the triangulation stays valid.
#ifndef aqmTriangulation_h
#define aqmTriangulation_h

#include "aqmMetric.h"

#include <array>
#include <functional>
#include <vector>

namespace aqm
{
class Triangulation
{
public:
  /// `segments` (pairs of point indices) are the constraints; the domain is what they enclose
  /// (even-odd). Throws InputError on coincident points or an unrecoverable segment.
  Triangulation(const std::vector<Vec2>& points, const std::vector<std::array<int, 2>>& segments);

  /// Flips interior, unconstrained edges until none fails the metric incircle test (or a budget of
  /// flips proportional to the size is spent, which bounds the time whatever the metric). Returns
  /// the number of flips.
  int FlipToMetricDelaunay(const std::function<Metric(Vec2)>& metric);

  /// The triangles kept (counter-clockwise), each with its three neighbours across the edges
  /// opposite its vertices (-1 on the boundary) and whether those edges are constrained.
  struct Triangle
  {
    std::array<int, 3> V;
    std::array<int, 3> N;
    std::array<bool, 3> Constrained;
  };
  std::vector<Triangle> Triangles() const;
  int GetNumberOfFlips() const { return this->Flips; }

private:
  struct Tri
  {
    std::array<int, 3> V;
    std::array<int, 3> N{ { -1, -1, -1 } }; // N[k]: across the edge opposite V[k]
    std::array<bool, 3> C{ { false, false, false } };
    bool Alive = true;
    bool Inside = false;
  };
  int NewTri(int a, int b, int c);
  int EdgeIndex(int t, int a, int b) const; // k such that edge k of t joins a and b
  int BackIndex(int n, int a, int b) const; // EdgeIndex in neighbour n, or -1 when there is none
  void Link(int t, int k, int u, int l);
  int Locate(Vec2 p, int start) const;
  void Insert(int v, int& hint);
  void Legalize(std::vector<std::pair<int, int>>& stack, int v);
  bool Flip(int t, int k); // flips edge k of t (must be flippable); returns true
  bool FindEdge(int a, int b, int& t, int& k) const;
  void RecoverSegment(int a, int b);
  void ClassifyInside();

  std::vector<Vec2> P;
  std::vector<Tri> T;
  std::vector<int> VertexTri; // one triangle incident to each vertex
  int NumInput = 0;
  int Flips = 0;
};
}

#endif
