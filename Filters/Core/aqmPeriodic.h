// Periodic boundaries: a boundary curve that is another translated (a channel's outlet its inlet,
// the sides of a unit cell) or rotated (the sides of a sector of a rotor) gets the same nodes,
// moved, so that a solver can tie each node of the image to its source (periodic boundary
// conditions; Gmsh's $Periodic section).
//
// The user gives rigid motions t (translations, rotations about a point). A boundary chain (the
// boundary between two consecutive corners, the curves of aqmBoundaryCurves.h) B is the image of
// a chain A by t when B's points are A's moved by t, one for one, in the same or the opposite
// order, within PeriodicTolerance of the domain's extent. Then (aqmBoundaryPacking.h) A is packed
// as any chain, and B's nodes are A's moved onto B's segments at the same parameters; the smoothing
// moves neither (Domain::Held); the split's midpoints on both lie half way along their polylines
// between corresponding nodes, so every node of B, corners included, has its source on A where t
// moves it back, to rounding.
//
// Errors (InputError): a motion not finite, or moving the domain's bounding box by less than the
// tolerance; a motion that maps no chain onto another; a chain that would be the image of two, or
// both an image and a source.
#ifndef aqmPeriodic_h
#define aqmPeriodic_h

#include "aqmDomain.h"

#include <functional>
#include <string>
#include <vector>

namespace aqm
{
/// How far apart the points of an image and its moved source may be, per unit of the
/// domain's extent (the bounding box's diagonal).
constexpr double PeriodicTolerance = 1e-7;

/// The periodic boundaries of `domain` under the motions `motions` (its chains cut at the corners
/// of Domain::Corners(l, featureAngleDeg)): the images with their sources, and the source chains.
/// `names` are the motions as the user gave them ("translation (100, 0)") and `toWorld` maps the
/// domain's points to the user's coordinates, for the errors. Throws InputError (above).
PeriodicSet FindPeriodicChains(
  const Domain& domain, const std::vector<Motion>& motions, double featureAngleDeg,
  const std::vector<std::string>& names,
  const std::function<Vec2(Vec2)>& toWorld = [](Vec2 p) { return p; });

/// With regions (aqmRegions.h): each region's periodic set, from the whole domain's (`whole`,
/// its periodic images set). A region's chain (between its corners, the interfaces' ends among
/// them) on an image of the whole domain is an image of the chain of a region, maybe another,
/// that the motion moves onto it, point for point; that chain is a source of its region. Throws
/// InputError when no region's chain is there (the regions meet the image and its source at
/// different places).
std::vector<PeriodicSet> RegionPeriodicSets(
  const std::vector<Domain>& regions, const Domain& whole, double featureAngleDeg,
  const std::function<Vec2(Vec2)>& toWorld = [](Vec2 p) { return p; });

/// For every point of `points` on a periodic image of `domain` (within 1e-9 of the extent, the
/// validity check's tolerance), the index of the point that the image's motion moves onto it
/// (within PeriodicTolerance: its source), -1 at
/// the others; a point on two images (the corners of a cell periodic both ways) the source of its
/// source, so that every image point names a point that is no image (its master). Throws InputError
/// when a point on an image has no source, or a point on a source no image (a mesh whose periodic
/// nodes do not match). `toWorld` maps points to the user's coordinates, for the errors.
std::vector<int> PeriodicSources(
  const Domain& domain, const std::vector<Vec2>& points,
  const std::function<Vec2(Vec2)>& toWorld = [](Vec2 p) { return p; });
}

#endif
