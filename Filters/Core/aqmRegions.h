// Material interfaces: a domain made of regions (materials, subdomains) that the mesh must
// follow, every element in one region and the nodes on an interface shared by the regions on
// either side of it.
//
// Each region is meshed as a domain of its own (MeshQuads) whose loops know, segment by segment,
// the region beyond (Domain::SetNeighbours):
//   1  an interface's ends are corners of both regions (where it meets the outer boundary or
//      another interface), whatever their angle;
//   2  its nodes are packed along it from its canonical end (aqmBoundaryPacking), so that both
//      regions place the same nodes, bit for bit;
//   3  the smoothing holds them (aqmQuadSmoothing), so they stay shared.
// Then the meshes are joined: each region's boundary points (of edges in one element) are welded
// to earlier regions' within 1e-9 of the domain's extent (the packed nodes coincide exactly, the
// split's midpoints on an interface to rounding). Nothing else couples the regions: each packs
// its interfaces' nodes itself (the same nodes as the region beyond, computed the same way) and
// holds them fixed, as a boundary's. The metric field is the whole domain's, so both sides read
// the same metric at the interface; the VTK input (aqm::ReadProblem) limits it along every
// region's loops as along curved walls (aqmCurvatureLimit.h), so along curved interfaces from
// either side, and the mesher counts folds at an interface as folds at a wall (CheckMesh's
// interfaceNodes: OnInterface below), which a stricter limit mends. The node limit
// (RectanglePackerSettings::MaximumNodes) holds for the regions' sum; the global alignment solve's
// (GlobalAlignmentOptions::MaxNodes) for each. On the packing port (JoinPackings) interface nodes
// keep their regions' kinds: boundary nodes, their ends corners.
#ifndef aqmRegions_h
#define aqmRegions_h

#include "aqmQuadMesher.h"

#include <vector>

namespace aqm
{
struct RegionMesh
{
  QuadMesh Mesh;                 ///< the regions' meshes joined (timings and counts summed)
  std::vector<int> CellRegion;   ///< per quad, then per triangle: the index of its region
  std::vector<char> OnInterface; ///< per point: 1 on an edge between two regions' cells
};

/// `whole` is the union of the regions (for the joined packing's boundary), `regions` the regions
/// with their neighbours set, `labels` their names in errors (empty: their indices). Throws
/// InputError (a region's own, as MeshQuads does, naming the region) or Aborted.
RegionMesh MeshRegions(const Domain& whole, const std::vector<Domain>& regions,
  const MetricField& field, const QuadMesherSettings& settings,
  const std::vector<int>& labels = {});
}

#endif
