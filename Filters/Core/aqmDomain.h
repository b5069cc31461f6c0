// The planar domain: closed boundary loops whose even-odd nesting gives the region and its holes.
//
// Construction validates the loops (finite coordinates, at least three distinct points, no crossing
// or self-intersection, non-zero area) and throws aqm::InputError naming the problem.
// Point-in-domain and segment-crossing queries use a raster of the boundary segments: O(1) on
// average.
#ifndef aqmDomain_h
#define aqmDomain_h

#include "aqmBoxTree.h"
#include "aqmMetric.h"

#include <functional>
#include <vector>

namespace aqm
{
/// A closed polyline; the last point is joined to the first (it is not repeated).
using Loop = std::vector<Vec2>;

/// Signed area of a closed polyline (the shoelace formula): positive counter-clockwise.
double SignedArea(const Loop& l);

/// Arc length along a closed polyline, from its first point in its order.
class LoopArc
{
public:
  explicit LoopArc(const Loop& loop);
  double Length() const { return this->S.back(); }
  /// The arc length of the point at parameter t in [0, 1] on the segment from point `segment`.
  double At(int segment, double t) const
  {
    return this->S[segment] + t * (this->S[segment + 1] - this->S[segment]);
  }
  /// The point at arc length t, taken modulo the length.
  Vec2 Point(double t) const;

private:
  const Loop& L;
  std::vector<double> S; ///< at each point, and the whole length at the end
};

/// Points First .. First + Count of loop Loop (mod its size): a boundary chain.
struct ChainRange
{
  int Loop = 0, First = 0, Count = 0;
};

/// A rigid motion of the plane, x -> R x + T, R the rotation whose cosine and sine are C and S (a
/// translation when C = 1 and S = 0).
struct Motion
{
  double C = 1.0, S = 0.0;
  Vec2 T;
  Vec2 operator()(Vec2 p) const { return { C * p.x - S * p.y + T.x, S * p.x + C * p.y + T.y }; }
  /// The point that the motion moves onto p.
  Vec2 Inverse(Vec2 p) const
  {
    const Vec2 q = p - T;
    return { C * q.x + S * q.y, C * q.y - S * q.x };
  }
};

/// A periodic image (aqmPeriodic.h): the chain Image (between two corners) is its source moved
/// by Map. Source holds the source's Count + 1 points as its own loop runs them (in
/// this domain or, with regions, in another region's); the image runs them in the same order or,
/// Reversed, in the opposite one (the image's point First + k is the source's point Count - k).
struct PeriodicChain
{
  ChainRange Image;
  Loop Source;
  bool Reversed = true;
  Motion Map;
};

/// A domain's periodic boundaries: its image chains, and the chains of its loops that are the
/// sources of images (here or in other regions), whose nodes must stay too.
struct PeriodicSet
{
  std::vector<PeriodicChain> Images;
  std::vector<ChainRange> Sources;
};

class Domain
{
public:
  explicit Domain(std::vector<Loop> loops);

  const std::vector<Loop>& GetLoops() const { return this->Loops; }
  /// Nesting depth of each loop (0 for outer loops, 1 for holes in them, ...).
  const std::vector<int>& GetDepths() const { return this->Depths; }
  /// Whether the domain lies on the left of loop l as its points run: an outer loop (even depth)
  /// stored counter-clockwise, a hole clockwise.
  bool DomainOnLeft(int l) const
  {
    return (SignedArea(this->Loops[l]) > 0.0) == (this->Depths[l] % 2 == 0);
  }
  Vec2 GetLo() const { return this->Lo; }
  Vec2 GetHi() const { return this->Hi; }
  double GetArea() const { return this->Area; }

  /// Even-odd inside test. Points on the boundary may go either way.
  bool Inside(Vec2 p) const;
  /// True when the segment a-b touches a boundary segment anywhere but at a: a may be a boundary
  /// node (on its segment, or at a vertex), b may not be on the boundary.
  bool Crosses(Vec2 a, Vec2 b) const;
  /// Integral of f over the domain (2x2 Gauss points on inner raster cells, 8x8 sub-samples on
  /// cells that hold boundary).
  double Integrate(const std::function<double(Vec2)>& f) const;
  /// A point of the boundary: on loop Loop, the segment from its point Index to Index + 1, at the
  /// parameter T in [0, 1] along it, at Distance from the query point.
  struct BoundaryPoint
  {
    int Loop = -1;
    int Index = -1;
    double T = 0.0;
    double Distance = 1e300;
  };
  /// The point of the boundary nearest to p (ties: the earlier segment in loop order, as a scan of
  /// every loop in order finds it), when one is within `near`; else the nearest anywhere, or with
  /// `wholeBoundary` false none (Loop is then -1). The raster's cells are searched in rings around
  /// p until no farther segment can be nearer (crowded cells as quadtrees): O(1) on average for
  /// points on or near the boundary, however finely it is drawn.
  /// A `near` not below 1e300 (or not finite) is no margin: the whole boundary, or none.
  /// `considered` (if given) counts the segments measured (for the tests).
  BoundaryPoint Nearest(
    Vec2 p, double near, bool wholeBoundary = true, int* considered = nullptr) const;
  /// Indices of the vertices of loop `l` whose turning angle exceeds `featureAngleDeg` by more
  /// than 1e-6 degrees (a regular 12-gon at 30 has no corner, whatever the rounding).
  /// With neighbours set (SetNeighbours), also every vertex where the region on the other side
  /// changes (each end of an interface), whatever its angle.
  std::vector<int> Corners(int l, double featureAngleDeg) const;

  /// Material interfaces (aqmRegions.h): for every loop, for every segment (from point k to k + 1),
  /// the region on its other side, or -1 (the outer boundary; the default). Boundary nodes on a
  /// segment with a region beyond it are shared with that region: its packing places them the same
  /// way from either side and the smoothing does not move them. Throws InputError on sizes that do
  /// not match the loops.
  void SetNeighbours(std::vector<std::vector<int>> neighbours);
  /// The region beyond segment `segment` of loop `l` (-1: none).
  int Neighbour(int l, int segment) const
  {
    return this->Neighbours.empty() ? -1 : this->Neighbours[l][segment];
  }
  bool HasInterfaces() const { return !this->Neighbours.empty(); }

  /// Periodic boundaries (aqmPeriodic.h): the image chains, each with its source, and the source
  /// chains of the loops. The boundary packing places an image's nodes where its source's are,
  /// translated; the smoothing moves the nodes of neither. Throws InputError on chains that are
  /// not in the loops.
  void SetPeriodic(PeriodicSet periodic);
  const std::vector<PeriodicChain>& GetPeriodic() const { return this->Periodic.Images; }
  /// The periodic chain whose image starts at point `first` of loop `l`, or null.
  const PeriodicChain* PeriodicImage(int l, int first) const;
  /// Whether the nodes on segment `segment` of loop `l` stay where the boundary packing put them:
  /// on an interface, or on a periodic chain (an image or a source).
  bool Held(int l, int segment) const
  {
    return this->Neighbour(l, segment) >= 0 ||
      (!this->PeriodicSegments.empty() && this->PeriodicSegments[l][segment]);
  }

private:
  struct Segment
  {
    int Loop;
    int Index; // segment from point Index to Index + 1 (mod size)
  };
  Vec2 A(const Segment& s) const { return this->Loops[s.Loop][s.Index]; }
  Vec2 B(const Segment& s) const
  {
    const Loop& l = this->Loops[s.Loop];
    return l[(s.Index + 1) % l.size()];
  }
  void BuildRaster();
  void CheckIntersections() const;
  size_t Cell(int i, int j) const { return static_cast<size_t>(j) * this->Nx + i; }
  int CellX(double x) const;
  int CellY(double y) const;
  Vec2 CellCentre(int i, int j) const;

  std::vector<Loop> Loops;
  std::vector<int> Depths;
  std::vector<std::vector<int>> Neighbours; ///< empty: no interfaces
  PeriodicSet Periodic;
  std::vector<std::vector<char>> PeriodicSegments; ///< empty: no periodic chains
  std::vector<Segment> Segments;
  Vec2 Lo, Hi;
  double Area = 0.0;
  // Raster: per cell, the segments touching it (CSR) and whether its centre is inside.
  int Nx = 1, Ny = 1;
  double Dx = 1.0, Dy = 1.0;
  std::vector<int> CellStart;
  std::vector<int> CellSegments;
  std::vector<char> CentreInside;
  // Cells whose centre lies on one of their segments (to rounding), sorted by cell: the point of
  // the cell that Inside starts from instead, off every segment (its status in CentreInside).
  std::vector<std::pair<size_t, Vec2>> OffCentre;
  Vec2 Reference(size_t c, int i, int j) const;
  // For Nearest: a cell holding many segments (a finely drawn wall in a large domain: the
  // airfoil's) is split as a quadtree (aqmBoxTree.h); the search skips its nodes farther than
  // the nearest found. CellTree: per cell, its root in SegmentTree, or -1.
  void BuildSegmentTrees();
  static constexpr int SegmentTreeDepth = 12; ///< levels below a raster cell at most
  std::vector<int> CellTree;
  BoxTree SegmentTree;
};
}

#endif
