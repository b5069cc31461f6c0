// The validity check that ships with the mesher (and runs in every test that makes a mesh): every
// element strictly convex and counter-clockwise, every interior edge shared by exactly two elements
// in opposite directions, boundary edges on the input boundary, every corner a node, the area that
// of the domain (the elements' area plus the slivers between the boundary edges, chords of the
// input boundary, and that boundary; relative error at most 1e-8).
#ifndef aqmMeshCheck_h
#define aqmMeshCheck_h

#include "aqmDomain.h"
#include "aqmQuadConversion.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace aqm
{
struct MeshValidity
{
  int Elements = 0;
  int NotConvex = 0;           ///< elements with a corner that is not strictly convex (or inverted)
  int NotConvexAtBoundary = 0; ///< those of them in the first two rows of cells at the boundary
  int NonManifoldEdges = 0;    ///< edges used by more than two elements
  int MisorientedEdges = 0;    ///< edges used twice in the same direction
  int BoundaryOffDomain =
    0; ///< boundary-edge nodes farther than 1e-9 (relative) from the input boundary
  int MissingCorners = 0; ///< corners of the input without a node
  double Area = 0.0;      ///< sum of the element areas
  double DomainArea = 0.0;
  /// Signed area between the boundary edges and the input boundary between their nodes (positive
  /// where the boundary bulges out of the mesh); Area + SliverArea is DomainArea for a mesh that
  /// covers the domain once.
  double SliverArea = 0.0;
  /// |Area + SliverArea - DomainArea| / DomainArea (0 without a domain).
  double AreaError() const
  {
    return DomainArea > 0.0 ? std::fabs(Area + SliverArea - DomainArea) / DomainArea : 0.0;
  }
  bool Valid() const
  {
    return Elements > 0 && NotConvex == 0 && NonManifoldEdges == 0 && MisorientedEdges == 0 &&
      BoundaryOffDomain == 0 && MissingCorners == 0 && AreaError() <= 1e-8;
  }
  std::string Describe() const;
  /// Whether the mesh's only flaw is elements that are not convex, most of them in the first two
  /// rows at the boundary (cells too long for a curved wall): what a stricter limit along curved
  /// walls mends.
  bool FoldsAtBoundary() const
  {
    return NotConvexMostlyAtBoundary() && NonManifoldEdges == 0 && MisorientedEdges == 0 &&
      BoundaryOffDomain == 0 && MissingCorners == 0;
  }
  /// Some elements are not convex, at least half of them in the first two rows at the boundary.
  bool NotConvexMostlyAtBoundary() const
  {
    return NotConvex > 0 && 2 * NotConvexAtBoundary >= NotConvex;
  }
  /// What to change when the mesh is not valid, where that can be told (empty otherwise).
  std::string Advice() const;
};

/// With no domain, the checks that need it (boundary on the input, corners, domain area) are
/// skipped. With `boundaryEdgesOut`, it receives the edges used by one element, directed with
/// their element on the left, in the order of their smaller node. `interfaceNodes` (per point,
/// nonzero on a material interface, aqmRegions.h) count as the boundary for the rows at it
/// (MeshValidity::NotConvexAtBoundary): a fold at a curved interface is a fold at a wall.
MeshValidity CheckMesh(const MixedMesh& mesh, const Domain* domain, double featureAngle,
  std::vector<std::pair<int, int>>* boundaryEdgesOut = nullptr,
  const std::vector<char>* interfaceNodes = nullptr);
}

#endif
