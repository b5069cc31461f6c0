#include "aqmRectanglePacker.h"

#include "aqmError.h"

#include <cmath>
#include <sstream>

namespace aqm
{
std::function<Metric(Vec2)> PackingMetric(const MetricField& field)
{
  return [&field](Vec2 p) { return field.At(p) * 0.25; };
}

double PredictNodeCount(const Domain& domain, const std::function<Metric(Vec2)>& packingMetric)
{
  const double area =
    domain.Integrate([&](Vec2 x) { return std::sqrt(std::max(0.0, packingMetric(x).Det())); });
  return area + 0.5 * BoundaryMetricLength(domain, packingMetric);
}

RectanglePacking PackRectangles(
  const Domain& domain, const MetricField& field, const RectanglePackerSettings& settings)
{
  const auto metric = PackingMetric(field);
  RectanglePacking out;
  out.PredictedCount = PredictNodeCount(domain, metric);
  if (!(out.PredictedCount <= settings.MaximumNodes))
  {
    std::ostringstream msg;
    msg << "the metric asks for about " << std::llround(out.PredictedCount)
        << " nodes, more than the limit of " << std::llround(settings.MaximumNodes)
        << " (raise the size scale or the node limit)";
    throw InputError(msg.str());
  }
  // Steps 1 and 2: corners, then boundary edges.
  out.Boundary = PackBoundary(domain, metric, settings.FeatureAngle, settings.MaximumBoundaryTurn);
  // Steps 3 and 4: faces; the cell centres are the nodes.
  out.Nodes = PackInterior(domain, metric, out.Boundary, settings.Packing);
  return out;
}
}
