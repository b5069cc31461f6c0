// How fast the metric turns against its cells (aqmMetricTurn.h): the measure on analytic fields
// whose turn over one cell is known, and the filters' report and warning.
#include "Core/aqmMetricTurn.h"
#include "aqmTest.h"

#include "vtkAnisotropicQuadMesher.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRectanglePacking.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <functional>
#include <string>

using namespace aqm;

namespace
{
/// Long side at angle Theta(p), sizes H2 and Aspect * H2.
class TurningField : public MetricField
{
public:
  TurningField(std::function<double(Vec2)> theta, double h2, double aspect)
    : Theta(std::move(theta))
    , H2(h2)
    , Aspect(aspect)
  {
  }
  Metric At(Vec2 p) const override
  {
    const double t = this->Theta(p);
    Frame f;
    f.e1 = { std::cos(t), std::sin(t) };
    f.e2 = { -f.e1.y, f.e1.x };
    f.h2 = this->H2;
    f.h1 = this->Aspect * this->H2;
    return Compose(f);
  }

private:
  std::function<double(Vec2)> Theta;
  double H2, Aspect;
};

Loop Square(double lo, double hi, bool counterClockwise)
{
  Loop l{ { lo, lo }, { hi, lo }, { hi, hi }, { lo, hi } };
  if (!counterClockwise)
  {
    std::reverse(l.begin(), l.end());
  }
  return l;
}

void CheckAnalytic()
{
  const Domain square({ Square(-1.0, 1.0, true) });
  const double h2 = 0.05, aspect = 4.0, h1 = aspect * h2;
  // theta linear: the turn over one cell is h1 |grad theta| exactly, at every sample.
  for (double k : { 0.0, 0.5, 2.0, 5.0 })
  {
    const TurningField fx([k](Vec2 p) { return k * p.x; }, h2, aspect);
    const TurningField fxy([k](Vec2 p) { return k * (p.x - 2.0 * p.y); }, h2, aspect);
    const MetricTurnReport rx = MeasureMetricTurn(square, fx);
    const MetricTurnReport rxy = MeasureMetricTurn(square, fxy);
    const double want = h1 * k, wantxy = h1 * k * std::sqrt(5.0);
    AQM_CHECK(rx.Samples == rx.DomainSamples && rx.Samples >= 9000,
      "every sample inside the square counts at aspect ratio 4: " << rx.Samples << " of "
                                                                  << rx.DomainSamples);
    AQM_CHECK(std::fabs(rx.Median - want) < 1e-9 && std::fabs(rx.Max - want) < 1e-9 &&
        std::fabs(rx.P90 - want) < 1e-9,
      "theta = " << k << " x: turn " << want << ", got median " << rx.Median << ", max " << rx.Max);
    if (2.0 * k * h1 < 0.5 * M_PI) // each component at most pi / 2 (below)
    {
      AQM_CHECK(std::fabs(rxy.Median - wantxy) < 1e-9 && std::fabs(rxy.Max - wantxy) < 1e-9,
        "theta = " << k << " (x - 2y): turn " << wantxy << ", got " << rxy.Median);
    }
    AQM_CHECK(rx.ShareAbove == (want > 0.2 ? 1.0 : 0.0) && rx.Warn == (want > 0.2),
      "theta = " << k << " x: share above 0.2 " << rx.ShareAbove << ", warn " << rx.Warn);
  }
  // Near isotropic: no sample (the axes hardly matter), no warning however fast they turn.
  {
    const TurningField f([](Vec2 p) { return 20.0 * p.x; }, h2, 1.5);
    const MetricTurnReport r = MeasureMetricTurn(square, f);
    AQM_CHECK(r.Samples == 0 && r.DomainSamples > 0 && !r.Warn,
      "aspect ratio 1.5: no sample, got " << r.Samples);
  }
  // Turning for x > 0.2 only, by 0.4 per cell there: above 0.2 for x > 0.2 (from x = 0.1 on the
  // difference sees part of the turn, half of it at 0.2), 0.4 of the area, no warning.
  {
    const TurningField f([](Vec2 p) { return p.x > 0.2 ? 2.0 * (p.x - 0.2) : 0.0; }, h2, aspect);
    const MetricTurnReport r = MeasureMetricTurn(square, f);
    AQM_CHECK(std::fabs(r.ShareAbove - 0.4) < 0.011 && !r.Warn,
      "half the square turning: share above 0.2 " << r.ShareAbove << ", warn " << r.Warn);
    AQM_CHECK(r.MaxAt.x > 0.0, "the largest turn on the turning half: " << r.MaxAt.x);
  }
  // An abrupt turn by 90 degrees across x = 0: a line's angle changes by at most pi / 2.
  {
    const TurningField f([](Vec2 p) { return p.x > 0.0 ? 0.5 * M_PI : 0.0; }, h2, aspect);
    const MetricTurnReport r = MeasureMetricTurn(square, f);
    AQM_CHECK(
      std::fabs(r.Max - 0.5 * M_PI) < 1e-9 && std::fabs(r.MaxAt.x) <= 0.5 * h1 && r.Median == 0.0,
      "abrupt turn: max " << r.Max << " at x = " << r.MaxAt.x << ", median " << r.Median);
  }
  // A hole: its samples are not the domain's.
  {
    const Domain holed({ Square(-1.0, 1.0, true), Square(-0.5, 0.5, false) });
    const TurningField f([](Vec2) { return 0.3; }, h2, aspect);
    const MetricTurnReport r = MeasureMetricTurn(holed, f);
    const MetricTurnReport whole = MeasureMetricTurn(square, f);
    const double share = static_cast<double>(r.DomainSamples) / whole.DomainSamples;
    AQM_CHECK(std::fabs(share - 0.75) < 0.02 && r.Max < 1e-12,
      "a hole of a quarter of the area: samples " << share << " of the square's, max " << r.Max);
  }
}

/// A square of side 2 as a 20 x 20 background mesh of quads, its metric's long side at angle k x.
vtkSmartPointer<vtkPolyData> TurningSquare(double k, double h2, double aspect)
{
  const int n = 20;
  std::vector<std::array<double, 3>> pts;
  std::vector<std::vector<vtkIdType>> quads;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      pts.push_back({ -1.0 + 2.0 * i / n, -1.0 + 2.0 * j / n, 0.0 });
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i;
      quads.push_back({ a, a + 1, a + n + 2, a + n + 1 });
    }
  }
  vtkSmartPointer<vtkPolyData> pd = aqmtest::MakePolyData(pts, quads, {});
  vtkNew<vtkDoubleArray> metric;
  metric->SetName("Metric");
  metric->SetNumberOfComponents(9);
  for (const auto& p : pts)
  {
    Frame f;
    f.e1 = { std::cos(k * p[0]), std::sin(k * p[0]) };
    f.e2 = { -f.e1.y, f.e1.x };
    f.h2 = h2;
    f.h1 = aspect * h2;
    const Metric m = Compose(f);
    const double t[9] = { m.xx, m.xy, 0.0, m.xy, m.yy, 0.0, 0.0, 0.0, m.yy };
    metric->InsertNextTuple(t);
  }
  pd->GetPointData()->AddArray(metric);
  return pd;
}

std::string Report(vtkDataObject* o)
{
  return aqmtest::FieldString(o, "MetricTurn");
}

void CheckFilters()
{
  // Long sides 0.2 turning by 0.1 (k = 0.5) and 0.6 (k = 3) over one cell.
  for (double k : { 0.5, 3.0 })
  {
    const bool fast = k * 0.2 > 0.2;
    vtkSmartPointer<vtkPolyData> input = TurningSquare(k, 0.05, 4.0);
    vtkNew<vtkAnisotropicQuadMesher> mesher;
    vtkNew<vtkRectanglePacking> packer;
    for (vtkAnisotropicMeshingBase* f : { static_cast<vtkAnisotropicMeshingBase*>(mesher),
           static_cast<vtkAnisotropicMeshingBase*>(packer) })
    {
      aqmtest::ErrorCapture errors(f);
      f->SetInputData(input);
      f->SetMetricMode(vtkAnisotropicMeshingBase::TENSOR);
      f->SetTensorArray("Metric");
      f->Update();
      const std::string what = std::string(f->GetClassName()) + ", k = " + std::to_string(k);
      const std::string report = Report(f->GetOutputDataObject(0));
      AQM_CHECK(errors.Count == errors.Warnings, what << ": no error, got " << errors.Text);
      AQM_CHECK(errors.Warnings == (fast ? 1 : 0) &&
          (errors.Text.find("turns by more than 0.2 radians over one cell") != std::string::npos) ==
            fast,
        what << ": a warning iff the metric turns fast, got " << errors.Text);
      AQM_CHECK(report.find(fast ? "\"Warn\": true" : "\"Warn\": false") != std::string::npos,
        what << ": the report says so, got " << report);
    }
    AQM_CHECK(mesher->GetOutput()->GetNumberOfCells() > 100,
      "k = " << k << ": a mesh all the same, " << mesher->GetOutput()->GetNumberOfCells()
             << " cells");
  }
}
}

int main()
{
  CheckAnalytic();
  CheckFilters();
  return aqmtest::Finish("TestMetricTurn");
}
