// The boundary curves of a mesh: the pieces of its boundary loops between consecutive corners of
// the domain, for boundary conditions (an inlet, an outlet, a wall) in the FE code that reads the
// mesh. A loop without corners (a circle), or with one, is one curve.
//
// Numbering, from 1: loop by loop in the order of aqm::ChainBoundaryLoops (by decreasing |area|,
// the outer boundary of a connected mesh first; the "BoundaryLoop" array and the .msh groups
// "boundary_k"); in each loop with the domain on the left (outer loops counter-clockwise, holes
// clockwise), from its lowest corner (smallest y, then smallest x). A rectangle's curves are then
// its bottom, right, top and left sides, in that order.
#ifndef aqmBoundaryCurves_h
#define aqmBoundaryCurves_h

#include "aqmDomain.h"
#include "aqmGmshWriter.h"

#include <vector>

namespace aqm
{
struct BoundaryCurves
{
  /// Per point: the curve of the boundary edge that leaves it (the next node of its loop), 0 at
  /// points off the boundary.
  std::vector<int> Curve;
  int Count = 0;
};

/// The curves of the boundary `loops` of a mesh with `points` (aqm::ChainBoundaryLoops' loops of
/// its boundary edges) on `domain`, whose corners are its vertices turning by more than
/// `cornerAngle` degrees (Domain::Corners; the mesher passes the smaller of FeatureAngle and
/// MaximumBoundaryTurn, and its validity check makes sure each corner is a node). Each corner is
/// the boundary node nearest to it within 1e-9 of the domain's extent. A loop with one corner is
/// one curve, from that corner round to it.
BoundaryCurves FindBoundaryCurves(const std::vector<Vec2>& points,
  const std::vector<BoundaryLoop>& loops, const Domain& domain, double cornerAngle);
}

#endif
