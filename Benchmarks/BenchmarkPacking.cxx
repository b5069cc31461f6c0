// Speed, memory and alternatives of the rectangle packing (issue 2). Not a test: it prints figures.
//
//   BenchmarkPacking DATA_DIR [--sizes 10000,60000,250000]
//
// Part 1, scaling: a square with a hole, a rotating anisotropic metric (aspect ratio 3, long side
// at angle 0.6 x + 0.3 y radians), sized for 10k, 60k and 250k nodes; time per stage, nodes per
// second, microseconds per node and peak memory (each size in a child process, so the peak is its
// own), on every core and on one. Part 2, alternatives: initial configuration (lattice / quadtree)
// x force (bubble / lattice) on the bundled cases, with the packing figures.
#include "Core/aqmBoundaryPacking.h"
#include "Core/aqmDomain.h"
#include "Core/aqmInteriorPacking.h"
#include "Core/aqmMetricField.h"
#include "Core/aqmPackingStats.h"
#include "Core/aqmRectanglePacker.h"
#include "aqmBenchmark.h"
#include "aqmBundledCases.h"
#include "aqmVTKInput.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkXMLPolyDataReader.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

using namespace aqm;

namespace
{
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

class RotatingField : public MetricField
{
public:
  explicit RotatingField(double h)
    : H(h)
  {
  }
  Metric At(Vec2 p) const override
  {
    const double t = 0.6 * p.x + 0.3 * p.y;
    return FromDirectionSizeAspect({ -std::sin(t), std::cos(t) }, this->H, 3.0);
  }

private:
  double H;
};

Domain SquareWithHole()
{
  Loop outer{ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  Loop hole;
  for (int k = 0; k < 64; ++k)
  {
    const double a = -2 * M_PI * k / 64;
    hole.push_back({ 0.6 + 0.15 * std::cos(a), 0.55 + 0.15 * std::sin(a) });
  }
  return Domain({ outer, hole });
}

long PeakKB()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

/// One scaling run; returns a table row.
std::string ScalingRun(int target, int threads)
{
  vtkSMPTools::Initialize(threads);
  const Domain domain = SquareWithHole();
  // Nodes ~ area / (4 h^2 * aspect) at packing size.
  const double h = std::sqrt(domain.GetArea() / (4.0 * 3.0 * target));
  const RotatingField field(h);
  const auto metric = PackingMetric(field);
  auto t0 = Clock::now();
  const BoundaryPacking boundary = PackBoundary(domain, metric, 30.0);
  const double tBoundary = Since(t0);
  PackingOptions options;
  t0 = Clock::now();
  const PackedNodes nodes = PackInterior(domain, metric, boundary, options);
  const double tInterior = Since(t0);
  RectanglePacking packing{ boundary, nodes, 0.0 };
  t0 = Clock::now();
  const PackingStatistics s = ComputePackingStatistics(domain, field, packing, 30.0);
  const double tStats = Since(t0);
  const double total = tBoundary + tInterior;
  char row[512];
  std::snprintf(row, sizeof(row),
    "| %7d | %d | %7.3f | %7.3f | %7.3f | %7.3f | %7.3f | %7.3f | %3d | %9.0f | %5.1f | %6.1f | "
    "%.3f | %.3f/%.3f/%.3f | %.1f |",
    s.Nodes, threads, tBoundary, nodes.InitialSeconds, nodes.DynamicsSeconds,
    nodes.PopulationSeconds, nodes.FinalSeconds, total, nodes.Iterations, s.Nodes / total,
    1e6 * total / s.Nodes, PeakKB() / 1024.0, s.CountOverPredicted, s.NearestP05, s.NearestMedian,
    s.NearestP95, s.AlignmentMedian);
  (void)tStats;
  return row;
}

}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: BenchmarkPacking DATA_DIR [--sizes N1,N2,...]\n");
    return 2;
  }
  const std::string dataDir = argv[1];
  const std::vector<int> sizes = aqmbench::Sizes(argc, argv, "--sizes", { 10000, 60000, 250000 });
  vtkSMPTools::SetBackend("STDThread");
  const int cores = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));

  std::printf("## Scaling (square with a hole, rotating metric, aspect ratio 3)\n\n");
  std::printf("Times in seconds. total = boundary + initial + dynamics + population + final (the "
              "statistics are not"
              " counted). Peak memory: the child process's maximum resident set.\n\n");
  std::printf("| nodes | threads | boundary | initial | dynamics | population | final | total | "
              "steps | nodes/s |"
              " us/node | peak MB | nodes/predicted | NN p5/median/p95 | alignment |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : sizes)
  {
    std::printf("%s\n", aqmbench::InChild([&] { return ScalingRun(n, cores); }).c_str());
    std::fflush(stdout);
  }
  std::printf("%s\n", aqmbench::InChild([&] { return ScalingRun(sizes.back(), 1); }).c_str());

  std::printf("\n## Alternatives on the bundled cases\n\n");
  std::printf("| case | initial | force | nodes/predicted | NN p5/median/p95 | alignment "
              "median/p90 | steps | seconds |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  vtkSMPTools::Initialize(cores);
  for (const auto& c : aqmcases::Cases)
  {
    const Problem pb = aqmcases::Read(dataDir, c.File, c.Mode);
    for (InitialConfiguration init : { InitialConfiguration::Phase, InitialConfiguration::Lattice,
           InitialConfiguration::Quadtree })
    {
      for (ForceModel force : { ForceModel::Lattice, ForceModel::Bubble })
      {
        RectanglePackerSettings settings;
        settings.Packing.Initial = init;
        settings.Packing.Force = force;
        const auto t0 = Clock::now();
        const RectanglePacking packing = PackRectangles(*pb.Dom, *pb.Field, settings);
        const double t = Since(t0);
        const PackingStatistics s = ComputePackingStatistics(*pb.Dom, *pb.Field, packing, 30.0);
        std::printf("| %s | %s | %s | %.3f | %.2f/%.2f/%.2f | %.1f/%.1f | %d | %.2f |\n", c.File,
          init == InitialConfiguration::Phase ? (s.PhaseGridNodes > 0 ? "phase" : "phase (lattice)")
            : init == InitialConfiguration::Lattice ? "lattice"
                                                    : "quadtree",
          force == ForceModel::Lattice ? "lattice" : "bubble", s.CountOverPredicted, s.NearestP05,
          s.NearestMedian, s.NearestP95, s.AlignmentMedian, s.AlignmentP90, s.Iterations, t);
      }
    }
  }
  return 0;
}
