#include "aqmMetricTurn.h"

#include "aqmStatistics.h"

#include <vtkSMPTools.h>

#include <vector>

namespace aqm
{
namespace
{
/// The angle (radians, in [-pi/2, pi/2]) from line direction a to line direction b (a line's
/// direction and its opposite are the same).
double LineAngle(Vec2 a, Vec2 b)
{
  double t = std::atan2(Cross(a, b), Dot(a, b));
  if (t > 0.5 * M_PI)
  {
    t -= M_PI;
  }
  else if (t < -0.5 * M_PI)
  {
    t += M_PI;
  }
  return t;
}
}

MetricTurnReport MeasureMetricTurn(
  const Domain& domain, const MetricField& field, const MetricTurnOptions& options)
{
  MetricTurnReport r;
  r.PoorTurn = options.PoorTurn;
  r.WarnShare = options.WarnShare;
  const Vec2 lo = domain.GetLo(), hi = domain.GetHi();
  const double cell = std::max(hi.x - lo.x, hi.y - lo.y) / std::max(2, options.Resolution);
  const int nx = std::max(1, static_cast<int>(std::ceil((hi.x - lo.x) / cell)));
  const int ny = std::max(1, static_cast<int>(std::ceil((hi.y - lo.y) / cell)));
  const vtkIdType n = static_cast<vtkIdType>(nx) * ny;
  auto centre = [&](vtkIdType k)
  {
    return Vec2{ lo.x + cell * (static_cast<double>(k % nx) + 0.5),
      lo.y + cell * (static_cast<double>(k / nx) + 0.5) };
  };
  // Per grid cell centre: -2 outside, -1 inside but below MinAspect, else the turn.
  std::vector<double> turn(static_cast<size_t>(n), -2.0);
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType k = b; k < e; ++k)
      {
        const Vec2 p = centre(k);
        if (!domain.Inside(p))
        {
          continue;
        }
        const Frame f = Decompose(field.At(p));
        if (f.Aspect() < options.MinAspect * (1.0 - 1e-9))
        {
          turn[k] = -1.0;
          continue;
        }
        double components[2] = { 0.0, 0.0 };
        const Vec2 axes[2] = { { 0.5 * f.h1, 0.0 }, { 0.0, 0.5 * f.h1 } };
        for (int c = 0; c < 2; ++c)
        {
          const Frame a = Decompose(field.At(p - axes[c])), z = Decompose(field.At(p + axes[c]));
          if (std::min(a.Aspect(), z.Aspect()) >= options.EndAspect * (1.0 - 1e-9))
          {
            components[c] = LineAngle(a.e1, z.e1);
          }
        }
        turn[k] = std::hypot(components[0], components[1]);
      }
    });
  std::vector<double> values;
  for (vtkIdType k = 0; k < n; ++k)
  {
    r.DomainSamples += turn[k] > -2.0;
    if (turn[k] < 0.0)
    {
      continue;
    }
    values.push_back(turn[k]);
    r.ShareAbove += turn[k] > options.PoorTurn;
    if (turn[k] > r.Max)
    {
      r.Max = turn[k];
      r.MaxAt = centre(k);
    }
  }
  r.Samples = static_cast<int>(values.size());
  if (r.Samples > 0)
  {
    r.ShareAbove /= r.Samples;
    r.Median = Percentile(values, 0.5);
    r.P90 = Percentile(values, 0.9);
  }
  r.Warn = r.Samples > 0 && r.ShareAbove >= options.WarnShare;
  return r;
}
}
