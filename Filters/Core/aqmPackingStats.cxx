#include "aqmPackingStats.h"

#include "aqmPointGrid.h"
#include "aqmStatistics.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

namespace aqm
{
PackingStatistics ComputePackingStatistics(const Domain& domain, const MetricField& field,
  const RectanglePacking& packing, double featureAngle)
{
  const auto metric = PackingMetric(field);
  const PackedNodes& nodes = packing.Nodes;
  PackingStatistics s;
  s.Nodes = static_cast<int>(nodes.X.size());
  s.Iterations = nodes.Iterations;
  s.PhaseGridNodes = nodes.PhaseGridNodes;
  s.PhaseLattice = nodes.PhaseStatus;
  for (int k : nodes.Kind)
  {
    s.Corners += k == Corner;
    s.BoundaryNodes += k == Boundary;
    s.InteriorNodes += k == Interior;
  }
  s.MetricArea =
    domain.Integrate([&](Vec2 x) { return std::sqrt(std::max(0.0, metric(x).Det())); });
  s.PredictedCount = PredictNodeCount(domain, metric);
  s.CountOverArea = s.Nodes / s.MetricArea;
  s.CountOverPredicted = s.Nodes / s.PredictedCount;
  s.CoveredOverArea = (s.InteriorNodes + 0.5 * (s.BoundaryNodes + s.Corners)) / s.MetricArea;

  // Nearest neighbours of interior nodes: distance with the metric at the pair's midpoint, angles
  // in each node's own metric.
  const Vec2 lo = domain.GetLo(), hi = domain.GetHi();
  PointGrid grid;
  grid.Reset(lo, hi, std::sqrt(2.0 * (hi.x - lo.x) * (hi.y - lo.y) / std::max(1, s.Nodes)));
  for (int i = 0; i < s.Nodes; ++i)
  {
    grid.Insert(i, nodes.X[i]);
  }
  // Per node (in parallel, each writing its own slots; gathered in node order): the nearest
  // distance, the four nearest neighbours' angles to the frame, and whether it is outside.
  std::vector<double> nearestOf(s.Nodes, -1.0), anglesOf(4 * static_cast<size_t>(s.Nodes), -1.0);
  std::vector<char> outside(s.Nodes, 0);
  vtkSMPTools::For(0, s.Nodes,
    [&](int b, int e)
    {
      // (distance, index, unit offset); only the points inside the box, ordered by distance and
      // then index, so that the figures do not depend on the order the grid visits points in.
      std::vector<std::tuple<double, int, Vec2>> near;
      for (int i = b; i < e; ++i)
      {
        if (nodes.Kind[i] != Interior)
        {
          continue;
        }
        outside[i] = !domain.Inside(nodes.X[i]);
        const Frame f = Decompose(metric(nodes.X[i]));
        for (double r = 2.0; r < 64.0; r *= 2.0)
        {
          near.clear();
          const Vec2 ext{ r * (f.h1 * std::fabs(f.e1.x) + f.h2 * std::fabs(f.e2.x)),
            r * (f.h1 * std::fabs(f.e1.y) + f.h2 * std::fabs(f.e2.y)) };
          grid.ForEachInBox(nodes.X[i], ext,
            [&](int j)
            {
              const Vec2 u = f.ToUnit(nodes.X[j] - nodes.X[i]);
              if (j != i && std::max(std::fabs(u.x), std::fabs(u.y)) <= r)
              {
                near.emplace_back(Norm(u), j, u);
              }
            });
          if (near.size() >= 4)
          {
            break;
          }
        }
        const size_t k4 = std::min<size_t>(4, near.size());
        // The nearest distance as the mesh quality measures an edge: with the metric at the pair's
        // midpoint (a node's own metric measures its neighbours on the finer side too short where
        // the sizes grade), over the nearest few in the node's own metric.
        const size_t k8 = std::min<size_t>(8, near.size());
        std::partial_sort(near.begin(), near.begin() + k8, near.end(),
          [](const auto& x, const auto& y) {
            return std::tie(std::get<0>(x), std::get<1>(x)) <
              std::tie(std::get<0>(y), std::get<1>(y));
          });
        for (size_t k = 0; k < k8; ++k)
        {
          const Vec2 d = f.FromUnit(std::get<2>(near[k]));
          const double l = metric(nodes.X[i] + 0.5 * d).Length(d);
          nearestOf[i] = nearestOf[i] < 0.0 ? l : std::min(nearestOf[i], l);
        }
        for (size_t k = 0; k < (f.Isotropic() ? 0 : k4); ++k) // isotropic: no axes
        {
          const Vec2 u = std::get<2>(near[k]);
          const double a = std::atan2(std::fabs(u.y), std::fabs(u.x)) * 180.0 / M_PI;
          anglesOf[4 * static_cast<size_t>(i) + k] = std::min(a, 90.0 - a);
        }
      }
    });
  std::vector<double> nearest, angles;
  for (int i = 0; i < s.Nodes; ++i)
  {
    s.InteriorOutside += outside[i];
    if (nearestOf[i] >= 0.0)
    {
      nearest.push_back(nearestOf[i]);
    }
    for (int k = 0; k < 4; ++k)
    {
      if (anglesOf[4 * static_cast<size_t>(i) + k] >= 0.0)
      {
        angles.push_back(anglesOf[4 * static_cast<size_t>(i) + k]);
      }
    }
  }
  s.NearestMedian = Percentile(nearest, 0.5);
  s.NearestP05 = Percentile(nearest, 0.05);
  s.NearestP95 = Percentile(nearest, 0.95);
  s.AlignmentMedian = Percentile(angles, 0.5);
  s.AlignmentP90 = Percentile(angles, 0.9);

  // Boundary: spacing, nodes on the polyline, corners present.
  const auto& loops = domain.GetLoops();
  const double tol = 1e-9 * Norm(hi - lo);
  std::vector<double> spacing;
  for (size_t l = 0; l < loops.size(); ++l)
  {
    const auto& ids = packing.Boundary.LoopNodes[l];
    for (size_t k = 0; k < ids.size(); ++k)
    {
      const Vec2 a = nodes.X[ids[k]], b = nodes.X[ids[(k + 1) % ids.size()]];
      spacing.push_back(metric(0.5 * (a + b)).Length(b - a));
      s.BoundaryOffPolyline += !(domain.Nearest(a, tol).Distance <= tol);
    }
    for (int c : domain.Corners(static_cast<int>(l), featureAngle))
    {
      bool found = false;
      for (int id : ids)
      {
        found = found || Norm(nodes.X[id] - loops[l][c]) <= tol;
      }
      s.MissingCorners += !found;
    }
  }
  s.BoundarySpacingMedian = Percentile(spacing, 0.5);
  s.BoundarySpacingP05 = Percentile(spacing, 0.05);
  s.BoundarySpacingP95 = Percentile(spacing, 0.95);
  return s;
}

std::string ToJson(const PackingStatistics& s)
{
  std::ostringstream o;
  o.precision(6);
  o << "{\"Nodes\": " << s.Nodes << ", \"Corners\": " << s.Corners
    << ", \"BoundaryNodes\": " << s.BoundaryNodes << ", \"InteriorNodes\": " << s.InteriorNodes
    << ", \"MetricArea\": " << s.MetricArea << ", \"PredictedCount\": " << s.PredictedCount
    << ", \"CountOverArea\": " << s.CountOverArea
    << ", \"CountOverPredicted\": " << s.CountOverPredicted
    << ", \"CoveredOverArea\": " << s.CoveredOverArea << ", \"NearestMedian\": " << s.NearestMedian
    << ", \"NearestP05\": " << s.NearestP05 << ", \"NearestP95\": " << s.NearestP95
    << ", \"AlignmentMedian\": " << s.AlignmentMedian << ", \"AlignmentP90\": " << s.AlignmentP90
    << ", \"BoundarySpacingMedian\": " << s.BoundarySpacingMedian
    << ", \"BoundarySpacingP05\": " << s.BoundarySpacingP05
    << ", \"BoundarySpacingP95\": " << s.BoundarySpacingP95
    << ", \"InteriorOutside\": " << s.InteriorOutside
    << ", \"BoundaryOffPolyline\": " << s.BoundaryOffPolyline
    << ", \"MissingCorners\": " << s.MissingCorners << ", \"Iterations\": " << s.Iterations
    << ", \"PhaseLattice\": \"" << s.PhaseLattice << "\", \"PhaseGridNodes\": " << s.PhaseGridNodes
    << "}";
  return o.str();
}
}
