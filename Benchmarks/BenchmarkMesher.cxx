// Speed, memory and quality of the whole mesher (issue 3). Not a test: it prints figures.
//
//   BenchmarkMesher DATA_DIR [--quads 10000,100000,1000000]
//
// Part 1, scaling: the unit square with a uniform metric (aspect ratio 3, long side at 20 degrees),
// sized for the given numbers of final quads; time per stage (packing, triangulation with metric
// flips, merging, splitting, smoothing, validity check, quality) and peak memory, each size in its
// own process.
// Part 2, quality on the bundled cases, with each addition beyond the paper (the metric merge
// score, the smoothing, the boundary sliding) on and off.
#include "Core/aqmMeshCheck.h"
#include "Core/aqmMeshQuality.h"
#include "Core/aqmQuadMesher.h"
#include "aqmBenchmark.h"
#include "aqmBundledCases.h"
#include "aqmVTKInput.h"

#include "vtkAnisotropicQuadMesher.h"
#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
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
std::string ScalingRun(int quads)
{
  const Domain domain({ { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } } });
  // About one final quad per unit of metric area: h^2 * aspect = area / quads.
  const double h = std::sqrt(1.0 / (3.0 * quads));
  const double a = 20.0 * M_PI / 180.0;
  UniformMetricField field(FromDirectionSizeAspect({ -std::sin(a), std::cos(a) }, h, 3.0));
  QuadMesherSettings settings;
  const auto t0 = Clock::now();
  QuadMesh result = MeshQuads(domain, field, settings);
  const double mesh = Since(t0);
  auto t1 = Clock::now();
  const MeshValidity v = CheckMesh(result.Mesh, &domain, 30.0);
  const double check = Since(t1);
  t1 = Clock::now();
  std::vector<Metric> metrics(result.Mesh.Points.size(), field.At({ 0, 0 }));
  const MeshQuality q = ComputeMeshQuality(result.Mesh, metrics);
  const double quality = Since(t1);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  char row[512];
  std::snprintf(row, sizeof(row),
    "| %8d | %7zu | %6.2f | %6.2f | %6.2f | %6.2f | %6.2f | %6.2f | %6.2f | %6.2f | %9.0f | %6.0f "
    "| %s | %.3f | %.2f |",
    q.Quads, result.Packing.Nodes.X.size(), result.PackSeconds, result.TriangulateSeconds,
    result.MergeSeconds, result.SplitSeconds, result.SmoothSeconds, check, quality,
    mesh + check + quality, q.Quads / (mesh + check + quality), u.ru_maxrss / 1024.0,
    v.Valid() ? "valid" : "INVALID", q.EdgesInBand, q.AlignmentMedian);
  return row;
}

/// The same case through vtkAnisotropicQuadMesher, as a user runs it: from the input polydata to
/// both outputs built (the mesh with its metric, quality arrays and summary; the packed cells).
std::string FilterRun(int quads)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const double corners[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell(4);
  for (const auto& c : corners)
  {
    polys->InsertCellPoint(points->InsertNextPoint(c[0], c[1], 0.0));
  }
  vtkNew<vtkPolyData> square;
  square->SetPoints(points);
  square->SetPolys(polys);
  vtkNew<vtkAnisotropicQuadMesher> mesher;
  mesher->SetInputData(square);
  mesher->SetUniformSize(std::sqrt(1.0 / (3.0 * quads)));
  mesher->SetUniformAspectRatio(3.0);
  mesher->SetUniformAngle(20.0);
  const auto t0 = Clock::now();
  mesher->Update();
  const double total = Since(t0);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  auto* timings = vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("Timings"));
  char row[1024];
  std::snprintf(row, sizeof(row), "| %8lld | %6.2f | %9.0f | %6.0f | %s |",
    static_cast<long long>(mesh->GetNumberOfCells()), total, mesh->GetNumberOfCells() / total,
    u.ru_maxrss / 1024.0, timings ? timings->GetValue(0).c_str() : "(no timings: failed)");
  return row;
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: BenchmarkMesher DATA_DIR [--quads N1,N2,...]\n");
    return 2;
  }
  const std::vector<int> sizes = aqmbench::Sizes(argc, argv, "--quads", { 10000, 100000, 1000000 });
  vtkSMPTools::SetBackend("STDThread");
  std::printf(
    "## Scaling (unit square, uniform metric, aspect ratio 3 at 20 degrees), %d threads\n\n",
    vtkSMPTools::GetEstimatedNumberOfThreads());
  std::printf(
    "Seconds per stage; total = mesh (pack + triangulate + merge + split + smooth) + check +"
    " quality. Peak: the child process's maximum resident set, MB.\n\n");
  std::printf(
    "| quads | nodes | pack | triangulate | merge | split | smooth | check | quality | total |"
    " quads/s | peak MB | validity | in band | alignment |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : sizes)
  {
    std::printf("%s\n", aqmbench::InChild([&] { return ScalingRun(n); }).c_str());
    std::fflush(stdout);
  }
  std::printf("\n## End to end through vtkAnisotropicQuadMesher (the same case)\n\n");
  std::printf(
    "From the input polydata to both outputs built: the mesh with its metric, quality"
    " arrays and summary, and the packed cells. Peak: the child's maximum resident set.\n\n");
  std::printf(
    "| quads | total s | quads/s | peak MB | seconds per stage |\n|---|---|---|---|---|\n");
  for (int n : sizes)
  {
    std::printf("%s\n", aqmbench::InChild([&] { return FilterRun(n); }).c_str());
    std::fflush(stdout);
  }
  std::printf("\n## Quality on the bundled cases, each addition beyond the paper on and off\n\n");
  std::printf(
    "Variants: all (metric merge score, augmenting paths taken when they gain, alignment sweeps"
    " and smoothing, both with boundary sliding), every augmenting path found (depth 3, as before"
    " the gain test), no augmenting paths, no triangle moves (valence cost 0), no recut of"
    " leftover triangles, no repair of the packed nodes' defects, no edge rotations at quads below "
    "a metric scaled Jacobian of 0.3, no"
    " repair of the alignment's count after the global solve, no"
    " edge-length"
    " repair, no least-squares polish after the global solve, no global alignment solve, no"
    " alignment sweeps, no sliding (neither in the alignment nor in the smoothing), no smoothing "
    "(no alignment either), paper's score (Omega)"
    " with the rest, paper (Omega, none of the rest).\n\n");
  std::printf(
    "| case | variant | quads | in band | alignment median/p90 | metric SJ min/mean/>0.5 |"
    " elements/metric area | irregular |\n|---|---|---|---|---|---|---|---|\n");
  struct Variant
  {
    const char* Name;
    MergeScore Score;
    int Smoothing;
    bool Slide;
    int Augment;
    double Cost;
    int Align;
    double Valence;
    bool Repair = true;
    bool Global = true;
    bool Recut = true;
    bool Rotate = true;
    bool AlignRepair = true;
    bool Polish = true;
    bool Defects = true;
  };
  const QuadMesherSettings defaults;
  const int sweeps = defaults.SmoothingIterations, align = defaults.Alignment.Sweeps;
  const int depth = defaults.AugmentDepth;
  const double cost = defaults.AugmentTriangleCost, valence = defaults.ValenceCost;
  const Variant variants[] = { { "all", MergeScore::Metric, sweeps, true, depth, cost, align,
                                 valence },
    { "every augmenting path (3)", MergeScore::Metric, sweeps, true, 3, -1.0, align, valence },
    { "no augmenting paths", MergeScore::Metric, sweeps, true, 0, cost, align, valence },
    { "no triangle moves", MergeScore::Metric, sweeps, true, depth, cost, align, 0.0 },
    { "no recut", MergeScore::Metric, sweeps, true, depth, cost, align, valence, true, true,
      false },
    { "no defect repair", MergeScore::Metric, sweeps, true, depth, cost, align, valence, true, true,
      true, true, true, true, false },
    { "no rotation", MergeScore::Metric, sweeps, true, depth, cost, align, valence, true, true,
      true, false },
    { "no alignment repair", MergeScore::Metric, sweeps, true, depth, cost, align, valence, true,
      true, true, true, false },
    { "no length repair", MergeScore::Metric, sweeps, true, depth, cost, align, valence, false },
    { "no alignment polish", MergeScore::Metric, sweeps, true, depth, cost, align, valence, true,
      true, true, true, true, false },
    { "no global alignment", MergeScore::Metric, sweeps, true, depth, cost, align, valence, true,
      false },
    { "no alignment sweeps", MergeScore::Metric, sweeps, true, depth, cost, 0, valence },
    { "no sliding", MergeScore::Metric, sweeps, false, depth, cost, align, valence },
    { "no smoothing", MergeScore::Metric, 0, false, depth, cost, 0, valence },
    { "Omega + the rest", MergeScore::Paper, sweeps, true, depth, cost, align, valence },
    { "paper", MergeScore::Paper, 0, false, 0, cost, 0, 0.0, false, false, false, false, false,
      true, false } };
  for (const auto& c : aqmcases::MesherCases)
  {
    const Problem pb = aqmcases::Read(argv[1], c.File, c.Mode);
    for (const Variant& variant : variants)
    {
      QuadMesherSettings settings;
      settings.Score = variant.Score;
      settings.SmoothingIterations = variant.Smoothing;
      settings.SlideBoundary = variant.Slide;
      settings.AugmentDepth = variant.Augment;
      settings.AugmentTriangleCost = variant.Cost;
      settings.Alignment.Sweeps = variant.Align;
      settings.ValenceCost = variant.Valence;
      settings.RepairEdgeLengths = variant.Repair;
      settings.Alignment.Global.Enabled = variant.Global;
      settings.RecutTriangles = variant.Recut;
      settings.RotatePoorQuads = variant.Rotate;
      settings.RepairAlignment = variant.AlignRepair;
      settings.Alignment.Global.Polish = variant.Polish;
      settings.RepairDefects = variant.Defects;
      const QuadMesh result = MeshQuads(*pb.Dom, *pb.Field, settings);
      const MeshQuality q = ComputeMeshQuality(result.Mesh, *pb.Field);
      const MeshValidity v = CheckMesh(result.Mesh, pb.Dom.get(), 30.0);
      std::printf("| %s | %s | %d | %.3f | %.1f/%.1f | %.2f/%.3f/%.3f | %.3f | %.3f |%s\n", c.File,
        variant.Name, q.Quads, q.EdgesInBand, q.AlignmentMedian, q.AlignmentP90,
        q.MetricJacobianMin, q.MetricJacobianMean, q.MetricJacobianAbove05,
        q.ElementsOverMetricArea, q.IrregularVertices, v.Valid() ? "" : " INVALID");
    }
  }
  // The figures of one run depend on incidental details (a seed, the sign of an eigenvector): the
  // spread over seeds says which differences between variants are real.
  std::printf("\n## Spread over the packing's seed (seeds 1 to 8)\n\n");
  std::printf("Mean [minimum, maximum] over the eight runs, with the default settings (all),"
              " without the triangle moves (valence cost 0), without the recut of leftover"
              " triangles, without the repair of the alignment's count, without the edge-length"
              " repair, without the metric's limit along curved walls (sagitta ratio 0; the"
              " figures then measured against the metric as given) and without the cross field"
              " that orients isotropic regions (each only where it changes the case), without"
              " the least-squares polish after the global solve, without the global alignment"
              " solve, and with the frontal lattice instead of the phase"
              " lattice as the initial configuration (where the phase lattice is used).\n\n");
  std::printf("| case | variant | in band | alignment median | alignment p90 | metric SJ min |"
              " irregular |\n|---|---|---|---|---|---|---|\n");
  struct SpreadVariant
  {
    const char* Name;
    double Valence;
    bool Repair;
    double Sagitta;
    bool Orient;
    bool Global = true;
    InitialConfiguration Initial = InitialConfiguration::Phase;
    bool Recut = true;
    bool AlignRepair = true;
    bool Polish = true;
    bool Defects = true;
  };
  const double sagitta = MetricOptions().SagittaRatio;
  const SpreadVariant spreadVariants[] = { { "all", valence, true, sagitta, true },
    { "no triangle moves", 0.0, true, sagitta, true },
    { "no recut", valence, true, sagitta, true, true, InitialConfiguration::Phase, false },
    { "no defect repair", valence, true, sagitta, true, true, InitialConfiguration::Phase, true,
      true, true, false },
    { "no alignment repair", valence, true, sagitta, true, true, InitialConfiguration::Phase, true,
      false },
    { "no length repair", valence, false, sagitta, true },
    { "no curvature limit", valence, true, 0.0, true },
    { "no cross field", valence, true, sagitta, false },
    { "no alignment polish", valence, true, sagitta, true, true, InitialConfiguration::Phase, true,
      true, false },
    { "no global alignment", valence, true, sagitta, true, false },
    { "frontal lattice", valence, true, sagitta, true, true, InitialConfiguration::Lattice } };
  for (const auto& c : aqmcases::MesherCases)
  {
    for (const SpreadVariant& variant : spreadVariants)
    {
      const Problem pb =
        aqmcases::Read(argv[1], c.File, c.Mode, 1.0, variant.Sagitta, variant.Orient);
      const Problem reference = aqmcases::Read(argv[1], c.File, c.Mode);
      if (variant.Sagitta == 0.0 && pb.CurvatureLimit.LimitedVertices == 0 &&
        reference.CurvatureLimit.LimitedVertices == 0)
      {
        continue; // the limit changes nothing on this case
      }
      if (!variant.Orient &&
        (reference.CrossField.IsotropicNodes == 0 ||
          reference.CrossField.IsotropicNodes == reference.CrossField.GridNodes))
      {
        continue; // no cross field on this case
      }
      if (variant.Initial != InitialConfiguration::Phase &&
        MeshQuads(*pb.Dom, *pb.Field, QuadMesherSettings()).Packing.Nodes.PhaseGridNodes == 0)
      {
        continue; // the phase lattice is not used on this case
      }
      std::vector<std::array<double, 5>> runs;
      int invalid = 0;
      for (int seed = 1; seed <= 8; ++seed)
      {
        QuadMesherSettings settings;
        settings.Packing.Packing.Seed = seed;
        settings.ValenceCost = variant.Valence;
        settings.RepairEdgeLengths = variant.Repair;
        settings.Alignment.Global.Enabled = variant.Global;
        settings.Packing.Packing.Initial = variant.Initial;
        settings.RecutTriangles = variant.Recut;
        settings.RepairAlignment = variant.AlignRepair;
        settings.Alignment.Global.Polish = variant.Polish;
        settings.RepairDefects = variant.Defects;
        const QuadMesh result = MeshQuads(*pb.Dom, *pb.Field, settings);
        const MeshQuality q = ComputeMeshQuality(result.Mesh, *pb.Field);
        invalid += !CheckMesh(result.Mesh, pb.Dom.get(), 30.0).Valid();
        runs.push_back({ q.EdgesInBand, q.AlignmentMedian, q.AlignmentP90, q.MetricJacobianMin,
          100.0 * q.IrregularVertices });
      }
      std::printf("| %s | %s%s |", c.File, variant.Name,
        invalid ? (" (" + std::to_string(invalid) + " of 8 INVALID)").c_str() : "");
      for (int k = 0; k < 5; ++k)
      {
        double lo = 1e300, hi = -1e300, sum = 0.0;
        for (const auto& r : runs)
        {
          lo = std::min(lo, r[k]);
          hi = std::max(hi, r[k]);
          sum += r[k];
        }
        const char* format = k == 0 || k == 3 ? " %.3f [%.3f, %.3f] |" : " %.1f [%.1f, %.1f] |";
        std::printf(format, sum / runs.size(), lo, hi);
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }

  // Robustness: every case at three sizes and ten seeds, each mesh checked.
  {
    int meshes = 0, invalid = 0;
    double worst = 1.0;
    std::string worstRun;
    for (const auto& c : aqmcases::MesherCases)
    {
      for (double scale : { 1.0, 0.7, 0.5 })
      {
        const Problem pb = aqmcases::Read(argv[1], c.File, c.Mode, scale);
        for (int seed = 1; seed <= 10; ++seed)
        {
          QuadMesherSettings settings;
          settings.Packing.Packing.Seed = seed;
          const QuadMesh result = MeshQuads(*pb.Dom, *pb.Field, settings);
          const MeshQuality q = ComputeMeshQuality(result.Mesh, *pb.Field);
          ++meshes;
          invalid += !CheckMesh(result.Mesh, pb.Dom.get(), 30.0).Valid();
          if (q.MetricJacobianMin < worst)
          {
            worst = q.MetricJacobianMin;
            worstRun = std::string(c.File) + ", sizes x" + std::to_string(scale).substr(0, 3) +
              ", seed " + std::to_string(seed);
          }
        }
      }
    }
    std::printf(
      "\n## Validity over sizes (x1, x0.7, x0.5) and seeds (1 to 10), default settings\n\n");
    std::printf("%d meshes, %d invalid; worst metric scaled Jacobian %.3f (%s)\n", meshes, invalid,
      worst, worstRun.c_str());
    std::fflush(stdout);
  }

  // The same cases with every size halved and quartered: the figures the bundled resolution
  // misses are the share of elements near the boundary and near singular points of the frame
  // field, so they approach the targets as that share falls.
  std::printf("\n## Quality against resolution (default settings, every size times the scale)\n\n");
  std::printf("| case | scale | quads | in band | alignment median/p90 | metric SJ min/mean/>0.5 |"
              " elements/metric area | irregular |\n|---|---|---|---|---|---|---|---|\n");
  for (const auto& c : aqmcases::MesherCases)
  {
    for (double scale : { 1.0, 0.5, 0.25 })
    {
      const Problem pb = aqmcases::Read(argv[1], c.File, c.Mode, scale);
      const QuadMesh result = MeshQuads(*pb.Dom, *pb.Field, QuadMesherSettings());
      const MeshQuality q = ComputeMeshQuality(result.Mesh, *pb.Field);
      const MeshValidity v = CheckMesh(result.Mesh, pb.Dom.get(), 30.0);
      std::printf("| %s | %.2f | %d | %.3f | %.1f/%.1f | %.2f/%.3f/%.3f | %.3f | %.3f |%s\n",
        c.File, scale, q.Quads, q.EdgesInBand, q.AlignmentMedian, q.AlignmentP90,
        q.MetricJacobianMin, q.MetricJacobianMean, q.MetricJacobianAbove05,
        q.ElementsOverMetricArea, q.IrregularVertices, v.Valid() ? "" : " INVALID");
      std::fflush(stdout);
    }
  }
  return 0;
}
