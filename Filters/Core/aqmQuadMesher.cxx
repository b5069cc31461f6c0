#include "aqmQuadMesher.h"

#include "aqmError.h"
#include "aqmQuadSmoothing.h"

#include <chrono>
#include <cmath>

namespace aqm
{
std::map<std::pair<int, int>, Vec2> BoundaryMidpoints(
  const Domain& domain, const BoundaryPacking& boundary)
{
  std::map<std::pair<int, int>, Vec2> out;
  const auto& loops = domain.GetLoops();
  for (size_t l = 0; l < loops.size(); ++l)
  {
    const LoopArc along(loops[l]);
    auto arc = [&](const BoundaryNode& b) { return along.At(b.Segment, b.T); };
    const auto& ids = boundary.LoopNodes[l];
    for (size_t k = 0; k < ids.size(); ++k)
    {
      const int a = ids[k], b = ids[(k + 1) % ids.size()];
      double sa = arc(boundary.Nodes[a]), sb = arc(boundary.Nodes[b]);
      if (sb <= sa)
      {
        sb += along.Length();
      }
      out[{ std::min(a, b), std::max(a, b) }] = along.Point(0.5 * (sa + sb));
    }
  }
  return out;
}

QuadMesh MeshQuads(
  const Domain& domain, const MetricField& field, const QuadMesherSettings& settings)
{
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t0)
  { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const auto metric = [&field](Vec2 p) { return field.At(p); };
  QuadMesh out;
  auto report = [&settings](const char* stage, double fraction)
  {
    if (settings.Progress && !settings.Progress(stage, fraction))
    {
      throw Aborted();
    }
    return true;
  };

  // Steps 1 to 4.
  auto t0 = Clock::now();
  RectanglePackerSettings packing = settings.Packing;
  packing.Packing.Progress = [&report](double f)
  { return report("Packing rectangular cells", 0.6 * f); };
  out.Packing = PackRectangles(domain, field, packing);
  out.PackSeconds = since(t0);

  // Step 5: constrained, then metric Delaunay.
  report("Triangulating the nodes", 0.6);
  t0 = Clock::now();
  std::vector<std::array<int, 2>> segments;
  for (const auto& ids : out.Packing.Boundary.LoopNodes)
  {
    for (size_t k = 0; k < ids.size(); ++k)
    {
      segments.push_back({ { ids[k], ids[(k + 1) % ids.size()] } });
    }
  }
  Triangulation triangulation(out.Packing.Nodes.X, segments);
  out.MetricFlips = triangulation.FlipToMetricDelaunay(metric);
  const auto triangles = triangulation.Triangles();
  out.TriangulateSeconds = since(t0);
  if (settings.Mode == OutputMode::Triangles)
  {
    out.Mesh.Points = out.Packing.Nodes.X;
    for (const auto& t : triangles)
    {
      out.Mesh.Triangles.push_back(t.V);
    }
    return out;
  }

  // Step 6.
  report("Merging triangles into quads", 0.7);
  t0 = Clock::now();
  out.Mesh = MergeTriangles(out.Packing.Nodes.X, triangles, metric, settings.Score,
    settings.AugmentDepth, settings.AugmentTriangleCost, settings.ValenceCost);
  if (settings.RecutTriangles)
  {
    out.Recuts = RecutLeftoverTriangles(out.Mesh, metric);
  }
  if (settings.RepairDefects)
  {
    DefectRepairOptions options = settings.DefectRepair;
    options.Score = settings.Score;
    options.AugmentDepth = settings.AugmentDepth;
    options.AugmentTriangleCost = settings.AugmentTriangleCost;
    options.ValenceCost = settings.ValenceCost;
    options.Recut = settings.RecutTriangles;
    // The sharp corners (the boundary's sides there less than 80 degrees apart: a trailing edge,
    // and re-entrant corners past 280 degrees), whose elements the repair leaves as they are.
    std::vector<char> corners(out.Packing.Boundary.Nodes.size(), 0);
    for (const auto& ids : out.Packing.Boundary.LoopNodes)
    {
      for (size_t k = 0; k < ids.size(); ++k)
      {
        const auto& nodes = out.Packing.Boundary.Nodes;
        const Vec2 x = nodes[ids[k]].X, a = nodes[ids[(k + ids.size() - 1) % ids.size()]].X,
                   b = nodes[ids[(k + 1) % ids.size()]].X;
        corners[ids[k]] = nodes[ids[k]].Corner && TurningAngle(a - x, b - x) < 80.0 * M_PI / 180.0;
      }
    }
    out.Defects =
      RepairLatticeDefects(out.Mesh, static_cast<int>(out.Packing.Boundary.Nodes.size()), metric,
        options, BoundaryMidpoints(domain, out.Packing.Boundary), corners);
  }
  out.MergeSeconds = since(t0);
  if (settings.Mode == OutputMode::QuadDominant)
  {
    return out;
  }

  // Step 7.
  report("Splitting into quads", 0.75);
  t0 = Clock::now();
  out.Mesh = SplitToQuads(out.Mesh, BoundaryMidpoints(domain, out.Packing.Boundary));
  out.SplitSeconds = since(t0);

  // Beyond the paper: smoothing that never lowers the worst metric quality.
  report("Smoothing the quads", 0.8);
  t0 = Clock::now();
  if (settings.SmoothingIterations > 0 || settings.Alignment.Sweeps > 0)
  {
    out.SmoothingMoves = SmoothQuads(
      out.Mesh, metric, settings.SmoothingIterations, settings.SlideBoundary ? &domain : nullptr,
      settings.Packing.FeatureAngle,
      [&report](double f) { return report("Smoothing the quads", 0.8 + 0.1 * f); },
      settings.Alignment, settings.RepairEdgeLengths, &out.GlobalAlignment);
  }
  if (settings.RepairAlignment && settings.SmoothingIterations > 0)
  {
    out.AlignmentMoves = RepairAlignmentCount(out.Mesh, metric);
  }
  if (settings.RotatePoorQuads && settings.SmoothingIterations > 0)
  {
    out.Rotations = RotatePoorQuadEdges(out.Mesh, metric);
  }
  out.SmoothSeconds = since(t0);
  return out;
}
}
