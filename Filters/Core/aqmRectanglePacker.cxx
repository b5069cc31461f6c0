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

void CheckNodeCount(double predicted, double maximum)
{
  if (!(predicted <= maximum))
  {
    std::ostringstream msg;
    msg << "the metric asks for about " << std::llround(predicted)
        << " nodes, more than the limit of " << std::llround(maximum)
        << " (raise the size scale or the node limit)";
    throw InputError(msg.str());
  }
}

RectanglePacking PackRectangles(
  const Domain& domain, const MetricField& field, const RectanglePackerSettings& settings)
{
  const auto metric = PackingMetric(field);
  RectanglePacking out;
  out.PredictedCount = PredictNodeCount(domain, metric);
  CheckNodeCount(out.PredictedCount, settings.MaximumNodes);
  // Steps 1 and 2: corners, then boundary edges.
  out.Boundary = PackBoundary(domain, metric, settings.FeatureAngle, settings.MaximumBoundaryTurn);
  // Steps 3 and 4: faces; the cell centres are the nodes.
  out.Nodes = PackInterior(domain, metric, out.Boundary, settings.Packing);
  return out;
}
}
