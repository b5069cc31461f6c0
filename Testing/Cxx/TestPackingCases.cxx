// The packing figures of issue 2 on the bundled cases (Data/), asserted against stated bounds.
//
// Usage: TestPackingCases DATA_DIR
#include "Core/aqmPackingStats.h"
#include "Core/aqmRectanglePacker.h"
#include "aqmBundledCases.h"
#include "aqmTest.h"
#include "aqmVTKInput.h"
#include "vtkRectanglePacking.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"

#include <cmath>
#include <sstream>

using namespace aqm;

namespace
{
struct Bounds
{
  double CountLo = 0.90, CountHi = 1.10; // nodes over the predicted count
  double MedianLo = 0.95, MedianHi = 1.05;
  double P05 = 0.80, P95 = 1.20;
  double Alignment = 10.0; // median, degrees
};

struct Case
{
  const char* File;
  int Mode; // 1 tensor "Metric", 2 direction X2 / BaseSize / AspectRatio
  Bounds B;
  double MaximumBoundaryTurn = 50.0;
  double SizeScale = 1.0;
  double SagittaRatio = MetricOptions().SagittaRatio;
};

/// Whether p is inside the domain by the even-odd rule over every segment of every loop (the
/// crossing number of the ray towards +x, half-open at vertices): a check of the packing that does
/// not go through Domain::Inside, which the packing and its statistics use (a raster cell whose
/// centre lay on a wall once put a strip of the solid inside for both, and the step's packing had
/// 98 nodes there).
bool InsideByAllSegments(const Domain& d, Vec2 p)
{
  bool in = false;
  for (const Loop& l : d.GetLoops())
  {
    for (size_t i = 0, j = l.size() - 1; i < l.size(); j = i++)
    {
      const Vec2 a = l[j], b = l[i];
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y))
      {
        in = !in;
      }
    }
  }
  return in;
}

void RunCase(const std::string& dir, const Case& c)
{
  const Problem pb = aqmcases::Read(dir, c.File, c.Mode, c.SizeScale, c.SagittaRatio);
  RectanglePackerSettings settings;
  settings.MaximumBoundaryTurn = c.MaximumBoundaryTurn;
  const RectanglePacking packing = PackRectangles(*pb.Dom, *pb.Field, settings);
  const PackingStatistics s =
    ComputePackingStatistics(*pb.Dom, *pb.Field, packing, settings.FeatureAngle);
  std::ostringstream name;
  name << c.File;
  if (c.SizeScale != 1.0)
  {
    name << " (sizes x" << c.SizeScale << ")";
  }
  const std::string n = name.str();
  std::cout << n << ": " << ToJson(s) << "\n";
  AQM_CHECK(s.CountOverPredicted >= c.B.CountLo && s.CountOverPredicted <= c.B.CountHi,
    n << " node count " << s.Nodes << " vs predicted " << s.PredictedCount);
  AQM_CHECK(s.CoveredOverArea >= c.B.CountLo && s.CoveredOverArea <= c.B.CountHi,
    n << " area covered by the cells over the metric area " << s.CoveredOverArea);
  AQM_CHECK(s.NearestMedian >= c.B.MedianLo && s.NearestMedian <= c.B.MedianHi,
    n << " nearest-neighbour median " << s.NearestMedian);
  AQM_CHECK(s.NearestP05 >= c.B.P05, n << " nearest-neighbour 5th percentile " << s.NearestP05);
  AQM_CHECK(s.NearestP95 <= c.B.P95, n << " nearest-neighbour 95th percentile " << s.NearestP95);
  AQM_CHECK(s.AlignmentMedian <= c.B.Alignment, n << " alignment median " << s.AlignmentMedian);
  AQM_CHECK(s.BoundarySpacingMedian >= 0.95 && s.BoundarySpacingMedian <= 1.05,
    n << " boundary spacing median " << s.BoundarySpacingMedian);
  AQM_CHECK(s.BoundarySpacingP05 >= 0.80 && s.BoundarySpacingP95 <= 1.20,
    n << " boundary spacing percentiles " << s.BoundarySpacingP05 << " " << s.BoundarySpacingP95);
  AQM_CHECK(s.InteriorOutside == 0, n << " interior nodes outside: " << s.InteriorOutside);
  int outside = 0;
  for (size_t i = 0; i < packing.Nodes.X.size(); ++i)
  {
    outside +=
      packing.Nodes.Kind[i] == Interior && !InsideByAllSegments(*pb.Dom, packing.Nodes.X[i]);
  }
  AQM_CHECK(outside == 0, n << " interior nodes outside by every segment's crossing: " << outside);
  AQM_CHECK(
    s.BoundaryOffPolyline == 0, n << " boundary nodes off the polyline: " << s.BoundaryOffPolyline);
  AQM_CHECK(s.MissingCorners == 0, n << " corners without a node: " << s.MissingCorners);
  AQM_CHECK(s.InteriorNodes > 0, n << " has interior nodes");
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestPackingCases DATA_DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  const Bounds standard; // issue 2's figures
  const Case cases[] = {
    { "fig10_disk.vtp", 2, standard },
    { "fig11_domain.vtp", 2, standard },
    { "rect30.vtp", 1, standard },
    { "boundary_layer.vtp", 1, standard },
    // Its holes (radius 6 and 8) are small beside the cells (4 to 16): the curvature rules (the
    // boundary's turn over a cell, the sagitta's limit on the metric) give them shorter cells than
    // the metric asks for, by design; without them the figures hold. (With the sagitta's limit the
    // cells cover 0.88 of the limited metric's area: its sizes change fast near the holes.)
    { "holes_reentrant.vtp", 2, standard, 180.0, 1.0, 0.0 },
    // The shock's band seeds the lattice, which cannot grow out into the coarse field across the
    // steep size gradient; the boundary's nodes must fill it. They did not while leaving a
    // boundary node along an axis-aligned side counted as crossing it: 41% of the nodes.
    { "shock_band.vtp", 2, standard, 50.0, 0.5 },
    // A backward-facing step whose inlet floor runs along the centre line of a row of the
    // domain's raster (Data/README.md).
    { "step_layers.vtp", 1, standard },
    { "ramp_layers.vtp", 1, standard },
  };
  for (const Case& c : cases)
  {
    RunCase(dir, c);
  }

  // Where the sizes grade fast the population control settles. Measured in one node's own units,
  // the thin band's nodes inserted where its size grows fastest were removed and inserted again
  // in every control, and its packing ran to the 200-step cap (204 steps with the final ones, on
  // every seed); measured by both nodes' sizes it stops after 61 to 78 (seeds 1 to 8).
  for (int seed = 1; seed <= 3; ++seed)
  {
    const Problem pb = aqmcases::Read(dir, "shock_band.vtp", 2, 1.0, MetricOptions().SagittaRatio);
    RectanglePackerSettings settings;
    settings.Packing.Seed = seed;
    const RectanglePacking packing = PackRectangles(*pb.Dom, *pb.Field, settings);
    const PackingStatistics s =
      ComputePackingStatistics(*pb.Dom, *pb.Field, packing, settings.FeatureAngle);
    AQM_CHECK(s.Iterations <= 150,
      "shock_band (seed " << seed << ") packs in " << s.Iterations << " steps, at most 150");
    AQM_CHECK(s.CountOverPredicted >= 0.95 && s.CountOverPredicted <= 1.05,
      "shock_band (seed " << seed << ") node count over predicted " << s.CountOverPredicted);
  }

  // The filter's output: one vertex and one rectangle per node, with the documented arrays.
  vtkNew<vtkRectanglePacking> filter;
  filter->SetInputData(aqmtest::ReadCase(dir, "rect30.vtp"));
  filter->SetMetricMode(vtkRectanglePacking::TENSOR);
  filter->SetTensorArray("Metric");
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  const vtkIdType nodes = out->GetNumberOfVerts();
  AQM_CHECK(nodes > 50, "rect30 packs more than 50 nodes");
  AQM_CHECK(out->GetNumberOfPolys() == nodes, "one rectangle per node");
  AQM_CHECK(out->GetNumberOfPoints() == 5 * nodes, "a centre and four corners per node");
  for (const char* a : { "Size", "AspectRatio", "Kind" })
  {
    AQM_CHECK(out->GetPointData()->GetArray(a) != nullptr, "point array " << a);
    AQM_CHECK(
      out->GetCellData()->GetArray(a) != nullptr || std::string(a) != "Kind", "cell array " << a);
  }
  // rect30: aspect ratio 4 everywhere, packed short side 2 * 2.5.
  vtkDataArray* aspect = out->GetPointData()->GetArray("AspectRatio");
  vtkDataArray* size = out->GetPointData()->GetArray("Size");
  for (vtkIdType i = 0; i < nodes; ++i)
  {
    AQM_CHECK(std::fabs(aspect->GetTuple1(i) - 4.0) < 1e-6, "aspect ratio 4 at node " << i);
    AQM_CHECK(std::fabs(size->GetTuple1(i) - 5.0) < 1e-6, "packed size 5 at node " << i);
  }
  filter->OutputRectanglesOff();
  filter->Update();
  AQM_CHECK(filter->GetOutput()->GetNumberOfPolys() == 0, "OutputRectangles off gives only nodes");
  return aqmtest::Finish("TestPackingCases");
}
