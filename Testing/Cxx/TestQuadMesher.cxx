// vtkAnisotropicQuadMesher on the bundled cases, in its three output modes: every output passes the
// validity check (the filter enforces it: an invalid mesh would be an error and an empty output),
// the all-quad mode gives only VTK_QUAD cells, and the counts relate as the templates say. The
// all-quad meshes' quality (Filters/Core/aqmMeshQuality.h) within the bounds issue 3 sets where
// they are met today (metric scaled Jacobian min >= 0.3, mean >= 0.9, share above 0.5 >= 0.98;
// elements over metric area in [0.85, 1.15]; edges in the metric band >= 0.9), the alignment's 90th
// percentile <= 10 degrees on the boundary layer, and guards on the rest (alignment median <= 6
// degrees, 10 on holes_reentrant; irregular vertices <= 11%; the targets are 3 degrees and 5%), and
// the triangle moves lower the irregular vertices' share, the edge-length repair raises the share
// in the band.
//
// Usage: TestQuadMesher DATA_DIR
#include "Core/aqmMeshCheck.h"
#include "Core/aqmMeshQuality.h"
#include "Core/aqmQuadMesher.h"
#include "aqmBundledCases.h"
#include "aqmTest.h"
#include "vtkAnisotropicQuadMesher.h"

#include "vtkCellType.h"
#include "vtkFieldData.h"
#include "vtkStringArray.h"

#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"
#include <cmath>

namespace
{
struct Counts
{
  vtkIdType Quads = 0, Triangles = 0, Points = 0;
  int Deleted = 0; ///< nodes the repair of the lattice's defects deleted
};

Counts Run(vtkPolyData* input, int metricMode, int outputMode, const std::string& name)
{
  vtkNew<vtkAnisotropicQuadMesher> mesher;
  aqmtest::ErrorCapture errors(mesher);
  mesher->SetInputData(input);
  mesher->SetMetricMode(metricMode);
  mesher->SetTensorArray("Metric");
  mesher->SetDirectionArray("X2");
  mesher->SetSizeArray("BaseSize");
  mesher->SetAspectRatioArray("AspectRatio");
  mesher->SetOutputMode(outputMode);
  mesher->Update();
  AQM_CHECK(
    errors.Count == 0, name << " mode " << outputMode << ": no error, got: " << errors.Text);
  Counts c;
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  c.Points = mesh->GetNumberOfPoints();
  const double deleted = aqmtest::JsonNumber(aqmtest::FieldString(mesh, "DefectRepair"), "Deleted");
  c.Deleted = std::isnan(deleted) ? 0 : static_cast<int>(deleted);
  for (vtkIdType i = 0; i < mesh->GetNumberOfCells(); ++i)
  {
    const int type = mesh->GetCellType(i);
    c.Quads += type == VTK_QUAD;
    c.Triangles += type == VTK_TRIANGLE;
  }
  AQM_CHECK(
    c.Quads + c.Triangles == mesh->GetNumberOfCells(), name << ": only quads and triangles");
  AQM_CHECK(
    mesher->GetPackedCells()->GetNumberOfVerts() > 0, name << ": the packed cells on port 1");
  std::cout << name << " mode " << outputMode << ": " << c.Points << " points, " << c.Quads
            << " quads, " << c.Triangles << " triangles\n";
  return c;
}
}

/// The conversion properties of the filter: their defaults are the core's, and each reaches the
/// core (the filter's mesh is the core's mesh with the same settings, point for point).
void ConversionProperties(const std::string& dir)
{
  vtkNew<vtkAnisotropicQuadMesher> mesher;
  const aqm::QuadMesherSettings core;
  AQM_CHECK(mesher->GetMergeScore() == static_cast<int>(core.Score) &&
      mesher->GetAugmentDepth() == core.AugmentDepth &&
      mesher->GetValenceCost() == core.ValenceCost &&
      mesher->GetRecutTriangles() == core.RecutTriangles &&
      mesher->GetRepairDefects() == core.RepairDefects &&
      mesher->GetAlignmentSweeps() == core.Alignment.Sweeps &&
      mesher->GetSmoothingIterations() == core.SmoothingIterations &&
      mesher->GetSlideBoundary() == core.SlideBoundary &&
      mesher->GetRepairEdgeLengths() == core.RepairEdgeLengths &&
      mesher->GetRotatePoorQuads() == core.RotatePoorQuads &&
      mesher->GetRepairAlignment() == core.RepairAlignment &&
      mesher->GetGlobalAlignment() == core.Alignment.Global.Enabled &&
      static_cast<size_t>(mesher->GetGlobalAlignmentMaxNodes()) == core.Alignment.Global.MaxNodes &&
      mesher->GetGlobalAlignmentWindowRings() == core.Alignment.Global.WindowRings,
    "the filter's conversion defaults are the core's");
  const auto& k = aqmcases::MesherCases[0];
  auto input = aqmtest::ReadCase(dir, k.File);
  const aqm::Problem pb = aqmcases::Read(dir, k.File, k.Mode);
  const aqm::QuadMesh defaults = aqm::MeshQuads(*pb.Dom, *pb.Field, core);
  struct Combination
  {
    int Score, Augment;
    double Valence;
    int Align, Smooth;
    bool Slide, Repair;
    int MaxNodes = 30000; // fig10 has about 500 free nodes: 100 moves a window of 100
    int Window = 6;       // 0: past MaxNodes, no solve
  };
  for (const Combination& c :
    { Combination{ 1, 0, 0.3, 5, 4, true, true }, Combination{ 0, 1, 0.3, 5, 4, true, true },
      Combination{ 0, 6, 0.0, 5, 4, true, true }, Combination{ 0, 6, 0.05, 5, 4, true, true },
      Combination{ 0, 0, 0.3, 0, 4, true, true }, Combination{ 0, 0, 0.3, 5, 0, true, true },
      Combination{ 0, 0, 0.3, 5, 4, false, true }, Combination{ 0, 6, 0.3, 5, 4, true, false },
      Combination{ 0, 6, 0.3, 5, 4, true, true, 100 },
      Combination{ 0, 6, 0.3, 5, 4, true, true, 100, 0 } })
  {
    aqm::QuadMesherSettings settings;
    settings.Score = static_cast<aqm::MergeScore>(c.Score);
    settings.AugmentDepth = c.Augment;
    settings.ValenceCost = c.Valence;
    settings.Alignment.Sweeps = c.Align;
    settings.SmoothingIterations = c.Smooth;
    settings.SlideBoundary = c.Slide;
    settings.RepairEdgeLengths = c.Repair;
    settings.Alignment.Global.MaxNodes = static_cast<size_t>(c.MaxNodes);
    settings.Alignment.Global.WindowRings = c.Window;
    const aqm::QuadMesh expected = aqm::MeshQuads(*pb.Dom, *pb.Field, settings);
    // Each combination's mesh differs from the defaults' (else a property the filter dropped
    // would go unseen).
    bool differs = expected.Mesh.Points.size() != defaults.Mesh.Points.size();
    for (size_t i = 0; !differs && i < expected.Mesh.Points.size(); ++i)
    {
      differs = Norm(expected.Mesh.Points[i] - defaults.Mesh.Points[i]) > 1e-12;
    }
    AQM_CHECK(differs,
      "combination " << c.Score << " " << c.Augment << " " << c.Valence << " " << c.Align << " "
                     << c.Smooth << " " << c.Slide << " " << c.Repair << " " << c.MaxNodes << " "
                     << c.Window << ": a mesh other than the defaults'");
    mesher->SetInputData(input);
    mesher->SetMetricMode(k.Mode);
    mesher->SetDirectionArray("X2");
    mesher->SetSizeArray("BaseSize");
    mesher->SetAspectRatioArray("AspectRatio");
    mesher->SetMergeScore(c.Score);
    mesher->SetAugmentDepth(c.Augment);
    mesher->SetValenceCost(c.Valence);
    mesher->SetAlignmentSweeps(c.Align);
    mesher->SetSmoothingIterations(c.Smooth);
    mesher->SetSlideBoundary(c.Slide);
    mesher->SetRepairEdgeLengths(c.Repair);
    mesher->SetGlobalAlignmentMaxNodes(c.MaxNodes);
    mesher->SetGlobalAlignmentWindowRings(c.Window);
    mesher->Update();
    vtkUnstructuredGrid* mesh = mesher->GetOutput();
    const std::string name = "score " + std::to_string(c.Score) + ", augment " +
      std::to_string(c.Augment) + ", valence cost " + std::to_string(c.Valence) + ", alignment " +
      std::to_string(c.Align) + ", smoothing " + std::to_string(c.Smooth) +
      (c.Slide ? ", sliding" : ", fixed boundary") + (c.Repair ? "" : ", no length repair") +
      ", global solve up to " + std::to_string(c.MaxNodes) + " nodes, window " +
      std::to_string(c.Window);
    AQM_CHECK(mesh->GetNumberOfPoints() == static_cast<vtkIdType>(expected.Mesh.Points.size()) &&
        mesh->GetNumberOfCells() == static_cast<vtkIdType>(expected.Mesh.Quads.size()),
      name << ": the filter's mesh has the core's counts");
    double worst = 0.0;
    for (vtkIdType i = 0;
         i < mesh->GetNumberOfPoints() && i < static_cast<vtkIdType>(expected.Mesh.Points.size());
         ++i)
    {
      const aqm::Vec2 w = pb.ToWorld(expected.Mesh.Points[i]);
      double x[3];
      mesh->GetPoint(i, x);
      worst = std::max(worst, std::max(std::fabs(x[0] - w.x), std::fabs(x[1] - w.y)));
    }
    AQM_CHECK(worst < 1e-9, name << ": the filter's points are the core's (" << worst << ")");
    // The summary says whether the global solve ran: enabled with the smoothing, past the node
    // limit on a window of at most that many nodes or, without a window, skipped, on free nodes
    // and keeping a round when it ran. With the paper's Omega (score 1) it may keep none (fig10
    // keeps none since the boundary is spaced in L^4): its quads are poorer, and a round that
    // worsens one is dropped.
    auto* report =
      vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("GlobalAlignment"));
    const std::string said = report && report->GetNumberOfValues() ? report->GetValue(0) : "";
    auto has = [&](const char* s) { return said.find(s) != std::string::npos; };
    const bool past = c.Smooth > 0 && c.MaxNodes < 1000, windowed = past && c.Window > 0;
    const bool ran = c.Smooth > 0 && (!past || windowed);
    const bool kept = !has("\"RoundKept\": 0,");
    const bool freeNodes = has("\"FreeNodes\": ") && !has("\"FreeNodes\": 0,");
    const double windowNodes = aqmtest::JsonNumber(said, "WindowNodes");
    AQM_CHECK(has("\"Enabled\": true") == (c.Smooth > 0) && freeNodes == (c.Smooth > 0) &&
        has("\"Skipped\": true") == (past && !windowed) && has("\"Windowed\": true") == windowed &&
        (windowed ? windowNodes > 0 && windowNodes <= c.MaxNodes : windowNodes == 0) &&
        (ran || !kept) && (!ran || c.Score != 0 || kept),
      name << ": the global solve's report " << said);
  }
}

/// Other seeds and sizes than the bundled ones: every mesh valid, the worst metric scaled Jacobian
/// at least 0.3 (BenchmarkMesher's sweep of 10 cases x 3 sizes x 10 seeds: 0.404 at worst, fig10 at
/// x1, seed 10, with the repair of the lattice's defects and its relaxed edits; 0.393 before them,
/// fig11 at x0.5, seed 7; 0.414 before the repair; this is a sample).
void OtherSeedsAndSizes(const std::string& dir)
{
  for (const auto& k : aqmcases::MesherCases)
  {
    const aqm::Problem pb = aqmcases::Read(dir, k.File, k.Mode, 0.7);
    for (int seed : { 2, 3, 4 })
    {
      aqm::QuadMesherSettings settings;
      settings.Packing.Packing.Seed = seed;
      const aqm::QuadMesh result = aqm::MeshQuads(*pb.Dom, *pb.Field, settings);
      const aqm::MeshQuality q = aqm::ComputeMeshQuality(result.Mesh, *pb.Field);
      const aqm::MeshValidity v = aqm::CheckMesh(result.Mesh, pb.Dom.get(), 30.0);
      const std::string name =
        std::string(k.File) + " (sizes x0.7, seed " + std::to_string(seed) + ")";
      AQM_CHECK(v.Valid(), name << ": " << v.Describe());
      AQM_CHECK(q.MetricJacobianMin >= 0.3, name << ": metric SJ min " << q.MetricJacobianMin);
    }
  }
}

/// The global alignment solve on meshes where none of its rounds is free of quads below their
/// floor: fig10 at sizes x0.25 (8,826 quads: 3 to 152 such quads a round), whose repair rounds from
/// the round with the fewest, holding their nodes, still give an aligned mesh (it was left as it
/// was before them: alignment 2.0 / 13.9 degrees, 1.3 / 10.1 with them); and fig11 at x0.5, seed
/// 10, where a corner quad fell from a metric scaled Jacobian of 0.55 to 0.35 by the quality
/// measure's metric (the mean of its nodes') while the solve guarded only the one at its centroid.
/// Each valid, aligned better and no poorer than the guard lets it be.
void GlobalAlignmentRepair(const std::string& dir)
{
  struct Case
  {
    int Index; // in aqmcases::MesherCases
    double Scale;
    int Seed;
  };
  for (const Case& c : { Case{ 0, 0.25, 1 }, Case{ 1, 0.5, 10 } })
  {
    const auto& k = aqmcases::MesherCases[c.Index];
    const aqm::Problem pb = aqmcases::Read(dir, k.File, k.Mode, c.Scale);
    aqm::QuadMesherSettings settings;
    settings.Packing.Packing.Seed = c.Seed;
    aqm::QuadMesherSettings noGlobal = settings;
    noGlobal.Alignment.Global.Enabled = false;
    const aqm::QuadMesh with = aqm::MeshQuads(*pb.Dom, *pb.Field, settings);
    const aqm::QuadMesh without = aqm::MeshQuads(*pb.Dom, *pb.Field, noGlobal);
    const aqm::MeshQuality q = aqm::ComputeMeshQuality(with.Mesh, *pb.Field);
    const aqm::MeshQuality lq = aqm::ComputeMeshQuality(without.Mesh, *pb.Field);
    const aqm::MeshValidity v = aqm::CheckMesh(with.Mesh, pb.Dom.get(), 30.0);
    const std::string name = std::string(k.File) + " (sizes x" + std::to_string(c.Scale) +
      ", seed " + std::to_string(c.Seed) + ")";
    AQM_CHECK(v.Valid(), name << ": " << v.Describe());
    AQM_CHECK(
      q.AlignmentMedian < lq.AlignmentMedian - 0.3 && q.AlignmentP90 < lq.AlignmentP90 - 2.0,
      name << ": alignment " << q.AlignmentMedian << " / " << q.AlignmentP90
           << " with the global solve, " << lq.AlignmentMedian << " / " << lq.AlignmentP90
           << " without");
    AQM_CHECK(q.MetricJacobianMin >= std::min(0.49, lq.MetricJacobianMin - 0.01) &&
        q.EdgesInBand >= lq.EdgesInBand - 0.02,
      name << ": metric SJ min " << q.MetricJacobianMin << " (" << lq.MetricJacobianMin
           << " without the solve), in band " << q.EdgesInBand << " (" << lq.EdgesInBand << ")");
  }
}

/// A spiky metric (Data/spiky_step.vtp: a backward-facing step whose layers were intersected by a
/// faulty formula, sizes from 2e-7 to 0.05 and aspect ratios up to 2e5 between neighbouring
/// points). The mesh is poor, as the metric asks, but valid: the global alignment solve let a quad
/// that was nearly flat before it lose 0.01 of its metric scaled Jacobian, past zero (291 quads
/// folded, and the mesher failed its validity check, before every quad's floor was kept above
/// half its quality before). The solve runs and keeps a round.
void SpikyMetric(const std::string& dir)
{
  const aqm::Problem pb = aqmcases::Read(dir, "spiky_step.vtp", 1);
  const aqm::QuadMesh result = aqm::MeshQuads(*pb.Dom, *pb.Field, aqm::QuadMesherSettings());
  const aqm::MeshValidity v = aqm::CheckMesh(result.Mesh, pb.Dom.get(), 30.0);
  AQM_CHECK(v.Valid(), "spiky_step.vtp: " << v.Describe());
  AQM_CHECK(result.GlobalAlignment.Round > 0,
    "spiky_step.vtp: the global alignment solve kept round " << result.GlobalAlignment.Round);
  AQM_CHECK(!result.Mesh.Quads.empty() && result.Mesh.Triangles.empty(),
    "spiky_step.vtp: an all-quad mesh (" << result.Mesh.Quads.size() << " quads, "
                                         << result.Mesh.Triangles.size() << " triangles)");
}

/// Boundary nodes sliding in the global alignment solve (GlobalAlignmentOptions::Slide): on fig11
/// its alignment median falls (0.95 to 0.86 degrees for seed 1 since the boundary is spaced in L^4,
/// 1.45 to 1.31 before, with Cauchy's reweighting; 2.1 to 1.8 with the linear one before the edges
/// leaving the band were held near their start lengths),
/// every boundary node stays on the input boundary (the validity check) and no quad falls below
/// the solve's floor.
void GlobalSliding(const std::string& dir)
{
  const auto& k = aqmcases::MesherCases[1];
  const aqm::Problem pb = aqmcases::Read(dir, k.File, k.Mode);
  aqm::QuadMesherSettings fixedBoundary;
  fixedBoundary.Alignment.Global.Slide = false;
  const aqm::QuadMesh with = aqm::MeshQuads(*pb.Dom, *pb.Field, aqm::QuadMesherSettings());
  const aqm::QuadMesh without = aqm::MeshQuads(*pb.Dom, *pb.Field, fixedBoundary);
  const aqm::MeshQuality q = aqm::ComputeMeshQuality(with.Mesh, *pb.Field);
  const aqm::MeshQuality lq = aqm::ComputeMeshQuality(without.Mesh, *pb.Field);
  const aqm::MeshValidity v = aqm::CheckMesh(with.Mesh, pb.Dom.get(), 30.0);
  AQM_CHECK(v.Valid(), k.File << " (boundary sliding in the solve): " << v.Describe());
  AQM_CHECK(q.AlignmentMedian < lq.AlignmentMedian - 0.05 &&
      q.MetricJacobianMin >= std::min(0.49, lq.MetricJacobianMin - 0.01),
    k.File << ": alignment median " << q.AlignmentMedian << ", metric SJ min "
           << q.MetricJacobianMin << " with the boundary sliding in the solve, "
           << lq.AlignmentMedian << " and " << lq.MetricJacobianMin << " without");
}

/// The global solve's window past its node limit (GlobalAlignmentOptions::WindowRings), on fig11
/// with the limit at 300 of its 1,700 free nodes and no move after the solve (the alignment's
/// repair and the rotations at poor quads off): the mesh valid, at most 300 nodes moved by the
/// window against the mesh without a solve (the same up to the solve, so every other node is
/// where that mesh has it), the alignment's median and share of edges more than 10 degrees off
/// lower, and the worst metric scaled Jacobian at the solve's floor of 0.5 or above (or where it
/// was).
void GlobalWindow(const std::string& dir)
{
  const auto& k = aqmcases::MesherCases[1];
  const aqm::Problem pb = aqmcases::Read(dir, k.File, k.Mode);
  aqm::QuadMesherSettings windowed;
  windowed.Alignment.Global.MaxNodes = 300;
  windowed.RepairAlignment = false;
  windowed.RotatePoorQuads = false;
  aqm::QuadMesherSettings skipped = windowed;
  skipped.Alignment.Global.WindowRings = 0;
  const aqm::QuadMesh with = aqm::MeshQuads(*pb.Dom, *pb.Field, windowed);
  const aqm::QuadMesh without = aqm::MeshQuads(*pb.Dom, *pb.Field, skipped);
  const aqm::MeshQuality q = aqm::ComputeMeshQuality(with.Mesh, *pb.Field);
  const aqm::MeshQuality lq = aqm::ComputeMeshQuality(without.Mesh, *pb.Field);
  const aqm::MeshValidity v = aqm::CheckMesh(with.Mesh, pb.Dom.get(), 30.0);
  AQM_CHECK(v.Valid(), k.File << " (the global solve on a window): " << v.Describe());
  size_t moved = 0;
  for (size_t i = 0; i < with.Mesh.Points.size() && i < without.Mesh.Points.size(); ++i)
  {
    moved += with.Mesh.Points[i].x != without.Mesh.Points[i].x ||
      with.Mesh.Points[i].y != without.Mesh.Points[i].y;
  }
  const aqm::GlobalAlignmentReport& r = with.GlobalAlignment;
  AQM_CHECK(with.Mesh.Points.size() == without.Mesh.Points.size() && moved > 0 && moved <= 300 &&
      r.Windowed && r.WindowNodes > 0 && r.WindowNodes <= 300 && r.FreeNodes > 1000 &&
      r.Round > 0 && !without.GlobalAlignment.Windowed && without.GlobalAlignment.Skipped,
    k.File << ": " << moved << " nodes moved by the window, report " << r.ToJson()
           << ", without it " << without.GlobalAlignment.ToJson());
  AQM_CHECK(q.AlignmentMedian < lq.AlignmentMedian && q.EdgesOff10Degrees < lq.EdgesOff10Degrees &&
      q.MetricJacobianMin >= std::min(0.5, lq.MetricJacobianMin) - 1e-9,
    k.File << ": alignment median " << q.AlignmentMedian << ", edges more than 10 degrees off "
           << q.EdgesOff10Degrees << ", metric SJ min " << q.MetricJacobianMin
           << " with the window, " << lq.AlignmentMedian << ", " << lq.EdgesOff10Degrees << " and "
           << lq.MetricJacobianMin << " without the solve");
}

/// The recut of leftover triangles (RecutTriangles) where it applies with seed 1: holes_reentrant
/// and the thin band, the repair of the lattice's defects off on both sides (it takes off, relaxed,
/// defects the recut would have). Each mesh is valid, the recut removes at least half a point of
/// irregular vertices, keeps the alignment median within half a degree and the worst metric
/// scaled Jacobian at 0.5 or above; the filter's property reaches the core (its mesh without the
/// recut is the core's, point for point).
void LeftoverRecut(const std::string& dir)
{
  for (const int c : { 4, 5 })
  {
    const auto& k = aqmcases::MesherCases[c];
    const aqm::Problem pb = aqmcases::Read(dir, k.File, k.Mode);
    aqm::QuadMesherSettings on;
    on.RepairDefects = false;
    aqm::QuadMesherSettings off = on;
    off.RecutTriangles = false;
    const aqm::QuadMesh with = aqm::MeshQuads(*pb.Dom, *pb.Field, on);
    const aqm::QuadMesh without = aqm::MeshQuads(*pb.Dom, *pb.Field, off);
    const aqm::MeshQuality q = aqm::ComputeMeshQuality(with.Mesh, *pb.Field);
    const aqm::MeshQuality lq = aqm::ComputeMeshQuality(without.Mesh, *pb.Field);
    const aqm::MeshValidity v = aqm::CheckMesh(with.Mesh, pb.Dom.get(), 30.0);
    const aqm::MeshValidity lv = aqm::CheckMesh(without.Mesh, pb.Dom.get(), 30.0);
    AQM_CHECK(v.Valid() && lv.Valid(),
      k.File << " with and without the recut: " << v.Describe() << "; " << lv.Describe());
    AQM_CHECK(with.Recuts > 0 && without.Recuts == 0 &&
        q.IrregularVertices <= lq.IrregularVertices - 0.005 &&
        q.AlignmentMedian <= lq.AlignmentMedian + 0.5 && q.MetricJacobianMin >= 0.5,
      k.File << ": " << with.Recuts << " recuts; irregular vertices " << q.IrregularVertices
             << " against " << lq.IrregularVertices << ", alignment median " << q.AlignmentMedian
             << " against " << lq.AlignmentMedian << ", metric SJ min " << q.MetricJacobianMin);
    vtkNew<vtkAnisotropicQuadMesher> mesher;
    mesher->SetInputData(aqmtest::ReadCase(dir, k.File));
    mesher->SetMetricMode(k.Mode);
    mesher->SetDirectionArray("X2");
    mesher->SetSizeArray("BaseSize");
    mesher->SetAspectRatioArray("AspectRatio");
    mesher->RecutTrianglesOff();
    mesher->RepairDefectsOff();
    mesher->Update();
    vtkUnstructuredGrid* mesh = mesher->GetOutput();
    double worst =
      mesh->GetNumberOfPoints() == static_cast<vtkIdType>(without.Mesh.Points.size()) ? 0.0 : 1e300;
    for (vtkIdType i = 0; worst < 1e300 && i < mesh->GetNumberOfPoints(); ++i)
    {
      const aqm::Vec2 w = pb.ToWorld(without.Mesh.Points[i]);
      double x[3];
      mesh->GetPoint(i, x);
      worst = std::max(worst, std::max(std::fabs(x[0] - w.x), std::fabs(x[1] - w.y)));
    }
    AQM_CHECK(
      mesh->GetNumberOfCells() == static_cast<vtkIdType>(without.Mesh.Quads.size()) && worst < 1e-9,
      k.File << ": the filter without the recut gives the core's mesh without it (points off by "
             << worst << ")");
  }
}

/// The initial configuration's phase lattice (aqmInteriorPacking.h) against the frontal one, where
/// it applies and the difference shows: fig10 at sizes x0.5 (alignment's 90th percentile 8.4
/// against 10.3 degrees, seed 1, both without the repair of the alignment's count; 8.5 against
/// 10.8 before the edge-length repair kept edges within 10 degrees, 13.5 before the boundary was
/// spaced in L^4: the margin asked is 1.5 degrees) and holes_reentrant at x0.25 (5.0 against
/// 11.3).
void PhaseInitial(const std::string& dir)
{
  struct Case
  {
    int Index; // in aqmcases::MesherCases
    double Scale;
  };
  for (const Case& c : { Case{ 0, 0.5 }, Case{ 4, 0.25 } })
  {
    const auto& k = aqmcases::MesherCases[c.Index];
    const aqm::Problem pb = aqmcases::Read(dir, k.File, k.Mode, c.Scale);
    // Both without the repair of the alignment's count, which takes the frontal lattice's 90th
    // percentile nearer (fig10 at x0.5: 7.0 against 8.5 degrees with it).
    aqm::QuadMesherSettings phase, frontal;
    phase.RepairAlignment = frontal.RepairAlignment = false;
    frontal.Packing.Packing.Initial = aqm::InitialConfiguration::Lattice;
    const aqm::QuadMesh with = aqm::MeshQuads(*pb.Dom, *pb.Field, phase);
    const aqm::QuadMesh without = aqm::MeshQuads(*pb.Dom, *pb.Field, frontal);
    const aqm::MeshQuality q = aqm::ComputeMeshQuality(with.Mesh, *pb.Field);
    const aqm::MeshQuality lq = aqm::ComputeMeshQuality(without.Mesh, *pb.Field);
    const aqm::MeshValidity v = aqm::CheckMesh(with.Mesh, pb.Dom.get(), 30.0);
    const std::string name = std::string(k.File) + " (sizes x" + std::to_string(c.Scale) + ")";
    AQM_CHECK(v.Valid(), name << ": " << v.Describe());
    AQM_CHECK(with.Packing.Nodes.PhaseGridNodes > 0,
      name << ": phase lattice not used (" << with.Packing.Nodes.PhaseStatus << ")");
    AQM_CHECK(q.AlignmentP90 <= 10.5 && q.AlignmentP90 < lq.AlignmentP90 - 1.5 &&
        q.AlignmentMedian <= lq.AlignmentMedian + 0.2,
      name << ": alignment " << q.AlignmentMedian << " / " << q.AlignmentP90
           << " from the phase lattice, " << lq.AlignmentMedian << " / " << lq.AlignmentP90
           << " from the frontal one");
    AQM_CHECK(q.MetricJacobianMin >= 0.3 && q.EdgesInBand >= lq.EdgesInBand - 0.01 &&
        q.IrregularVertices <= lq.IrregularVertices + 0.01,
      name << ": metric SJ min " << q.MetricJacobianMin << ", in band " << q.EdgesInBand << " ("
           << lq.EdgesInBand << "), irregular " << q.IrregularVertices << " ("
           << lq.IrregularVertices << ")");
  }
}

/// Closed polylines from point loops (the loops-only input mode).
vtkSmartPointer<vtkPolyData> Loops(const std::vector<std::vector<std::array<double, 2>>>& loops)
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<vtkIdType>> lines;
  for (const auto& loop : loops)
  {
    std::vector<vtkIdType> ids;
    for (const auto& p : loop)
    {
      ids.push_back(static_cast<vtkIdType>(points.size()));
      points.push_back({ p[0], p[1], 0.0 });
    }
    ids.push_back(ids.front());
    lines.push_back(ids);
  }
  return aqmtest::MakePolyData(points, {}, lines);
}

/// Domains that are hard for the packing (narrower than an element, slits, spikes, a hole almost on
/// the boundary), at sizes from coarser than the features to fine: each must give a valid mesh or
/// a clear error with an empty output, never a crash or an invalid mesh.
void HardDomains()
{
  using Loop = std::vector<std::array<double, 2>>;
  Loop comb{ { 0, 0 }, { 10, 0 }, { 10, 2 } };
  for (int j = 0; j < 9; ++j)
  {
    const double x = 9.5 - j;
    comb.insert(comb.end(), { { x, 2 }, { x, 0.3 }, { x - 0.3, 0.3 }, { x - 0.3, 2 } });
  }
  comb.push_back({ 0, 2 });
  Loop star;
  for (int k = 0; k < 20; ++k)
  {
    const double r = k % 2 == 0 ? 10.0 : 1.0, t = 2.0 * M_PI * k / 20;
    star.push_back({ r * std::cos(t), r * std::sin(t) });
  }
  const std::vector<std::pair<const char*, std::vector<Loop>>> domains = {
    { "channel 0.05 wide", { { { 0, 0 }, { 10, 0 }, { 10, 0.05 }, { 0, 0.05 } } } },
    { "comb", { comb } },
    { "hole 0.02 from the boundary",
      { { { 0, 0 }, { 10, 0 }, { 10, 10 }, { 0, 10 } },
        { { 4, 0.02 }, { 4, 2 }, { 6, 2 }, { 6, 0.02 } } } },
    { "spike", { { { 0, 0 }, { 10, 0 }, { 10, 10 }, { 5, 0.01 }, { 0, 10 } } } },
    { "star", { star } },
  };
  for (const auto& [name, loops] : domains)
  {
    for (double size : { 0.0, 0.3, 0.05 })
    {
      vtkNew<vtkAnisotropicQuadMesher> mesher;
      aqmtest::ErrorCapture errors(mesher);
      mesher->SetInputData(Loops(loops));
      mesher->SetUniformSize(size);
      mesher->SetUniformAspectRatio(3.0);
      mesher->SetUniformAngle(30.0);
      mesher->Update();
      vtkUnstructuredGrid* mesh = mesher->GetOutput();
      auto* v =
        vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("MeshValidity"));
      const std::string validity = v ? v->GetValue(0) : "";
      std::cout << name << ", size " << size << ": " << mesh->GetNumberOfCells() << " quads"
                << (errors.Count ? ", error: " + errors.Text.substr(0, 120) : "") << "\n";
      if (errors.Count > 0)
      {
        AQM_CHECK(mesh->GetNumberOfCells() == 0, name << ": an error leaves the output empty");
        continue;
      }
      AQM_CHECK(mesh->GetNumberOfCells() > 0 && aqmtest::IsValidMesh(validity),
        name << ", size " << size << ": a valid mesh, got " << validity);
    }
  }
}

/// The n x n unit quads on [0, n]^2, counter-clockwise; point (i, j) is number (n + 1) j + i, the
/// quads row by row.
aqm::MixedMesh UnitGrid(int n)
{
  aqm::MixedMesh m;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      m.Points.push_back({ static_cast<double>(i), static_cast<double>(j) });
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int c = (n + 1) * j + i;
      m.Quads.push_back({ { c, c + 1, c + n + 2, c + n + 1 } });
    }
  }
  return m;
}

/// A wall-resolved boundary layer as CFD asks for it: the unit square, cells 0.02 along the wall
/// y = 0 and h = 1e-5 + 0.05 y across it (aspect ratio 2000 at the wall, sizes graded by 5000),
/// the metric on a background mesh of rows a quarter of the local size apart.
void WallResolvedLayer()
{
  std::vector<double> ys{ 0.0 };
  while (ys.back() < 1.0)
  {
    ys.push_back(std::min(1.0, ys.back() + 0.25 * (1e-5 + 0.05 * ys.back())));
  }
  const int nx = 21;
  std::vector<aqm::Vec2> points;
  std::vector<aqm::Metric> metrics;
  std::vector<std::array<int, 3>> triangles;
  for (size_t j = 0; j < ys.size(); ++j)
  {
    const double h = 1e-5 + 0.05 * ys[j];
    for (int i = 0; i < nx; ++i)
    {
      points.push_back({ i / (nx - 1.0), ys[j] });
      metrics.push_back({ 1.0 / (0.02 * 0.02), 0.0, 1.0 / (h * h) });
      if (j > 0 && i > 0)
      {
        const int c = static_cast<int>(j) * nx + i;
        triangles.push_back({ { c - nx - 1, c - nx, c } });
        triangles.push_back({ { c - nx - 1, c, c - 1 } });
      }
    }
  }
  const aqm::MeshMetricField field(points, triangles, metrics);
  const aqm::Domain square({ { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } } });
  const aqm::QuadMesh result = aqm::MeshQuads(square, field, aqm::QuadMesherSettings());
  const aqm::MeshValidity v = aqm::CheckMesh(result.Mesh, &square, 30.0);
  const aqm::MeshQuality q = aqm::ComputeMeshQuality(result.Mesh, field);
  std::cout << "wall-resolved layer: " << q.Quads << " quads, in band " << q.EdgesInBand
            << ", alignment " << q.AlignmentMedian << "/" << q.AlignmentP90 << ", metric SJ "
            << q.MetricJacobianMin << "/" << q.MetricJacobianMean << ", elements/area "
            << q.ElementsOverMetricArea << ", irregular " << q.IrregularVertices << "\n";
  AQM_CHECK(v.Valid(), "wall-resolved layer: " << v.Describe());
  // Guards near today's figures (band 1.000, p90 0.7 degrees since the layer grows from its wall,
  // 2.6 before; SJ min 0.99, count 0.998, irregular 0).
  AQM_CHECK(q.EdgesInBand >= 0.98 && q.AlignmentP90 <= 4.0 && q.MetricJacobianMin >= 0.8 &&
      q.ElementsOverMetricArea >= 0.95 && q.ElementsOverMetricArea <= 1.05 &&
      q.IrregularVertices <= 0.01,
    "wall-resolved layer (aspect ratio 2000 at the wall) meets the targets");
}

/// The bundled cases: every stage's counts, issue 3's targets where they are met, and each
/// addition past the paper against none.
void BundledCases(const char* dir)
{
  double mediansWith = 0.0, mediansWithout = 0.0;
  for (const auto& k : aqmcases::MesherCases)
  {
    auto input = aqmtest::ReadCase(dir, k.File);
    const Counts tri = Run(input, k.Mode, vtkAnisotropicQuadMesher::TRIANGLES, k.File);
    const Counts dom = Run(input, k.Mode, vtkAnisotropicQuadMesher::QUAD_DOMINANT, k.File);
    const Counts all = Run(input, k.Mode, vtkAnisotropicQuadMesher::ALL_QUAD, k.File);
    AQM_CHECK(
      tri.Quads == 0 && tri.Triangles > 0, k.File << ": the triangulation has only triangles");
    // Each interior node the repair of the lattice's defects deletes takes two triangles off.
    AQM_CHECK(tri.Deleted == 0 && 2 * dom.Quads + dom.Triangles == tri.Triangles - 2 * dom.Deleted,
      k.File << ": each quad merges two triangles (" << dom.Deleted << " nodes deleted)");
    AQM_CHECK(dom.Quads > dom.Triangles, k.File << ": most triangles are merged");
    AQM_CHECK(all.Triangles == 0, k.File << ": all-quad has no triangle");
    AQM_CHECK(all.Quads == 4 * dom.Quads + 3 * dom.Triangles, k.File << ": the templates' counts");

    const aqm::Problem pb = aqmcases::Read(dir, k.File, k.Mode);
    const aqm::QuadMesh result = aqm::MeshQuads(*pb.Dom, *pb.Field, aqm::QuadMesherSettings());
    const aqm::MeshQuality q = aqm::ComputeMeshQuality(result.Mesh, *pb.Field);
    const aqm::MeshValidity v = aqm::CheckMesh(result.Mesh, pb.Dom.get(), 30.0);
    const std::string name = k.File;
    const double band = 0.9; // holes 0.912 (the edge-length repair; 0.888 without it)
    std::cout << name << ": " << q.ToJson() << "\n";
    AQM_CHECK(v.Valid(), name << ": " << v.Describe());
    AQM_CHECK(q.EdgesInBand >= band, name << ": edges in band " << q.EdgesInBand);
    AQM_CHECK(q.MetricJacobianMin >= 0.3, name << ": metric SJ min " << q.MetricJacobianMin);
    AQM_CHECK(q.MetricJacobianMean >= 0.9, name << ": metric SJ mean " << q.MetricJacobianMean);
    AQM_CHECK(q.MetricJacobianAbove05 >= 0.98, name << ": SJ > 0.5 " << q.MetricJacobianAbove05);
    AQM_CHECK(q.ElementsOverMetricArea >= 0.85 && q.ElementsOverMetricArea <= 1.15,
      name << ": elements / metric area " << q.ElementsOverMetricArea);
    // Issue 3's target for the median, 3 degrees, on every case (fig10 1.7, fig11 1.3, rect30 1.1,
    // holes 2.6, the band 1.7, the cylinder 0.1, the airfoil 0.9; holes was 9.3 before the global
    // alignment solve, 5.1 before it held the edges leaving the band near their start lengths,
    // 4.1 before Cauchy's weights). The 90th percentile's target, 10 degrees, is met on the
    // boundary layer (0.0, grown from its wall; the guard below, 2 degrees, fails if it is not:
    // 8.4 then), the cylinder and the airfoil (below).
    const double alignment = 3.0;
    AQM_CHECK(q.AlignmentMedian <= alignment, name << ": alignment median " << q.AlignmentMedian);
    if (name == "boundary_layer.vtp")
    {
      AQM_CHECK(q.AlignmentP90 <= 2.0, name << ": alignment p90 " << q.AlignmentP90);
    }
    if (name == "cylinder_layer.vtp" || name == "airfoil_layer.vtp" || name == "step_layers.vtp" ||
      name == "ramp_layers.vtp")
    {
      // Every target (the cylinder: median 0.1 degrees, p90 1.1, irregular 2.2%, one mesh for every
      // seed, its layer grown from the wall; the p90 was 17.7 to 18.4 before, 19.1 to 20.4 before
      // its isotropic far field was oriented, aqmCrossField.h; the airfoil: 0.9 / 7.9 degrees,
      // 2.3%, its p90 11.1 before the global solve held the edges leaving the band near their
      // start lengths; the step: 0.0 / 1.5 degrees, 0.8%; the ramp: 0.0 / 1.6 degrees, 1.1%).
      AQM_CHECK(q.AlignmentMedian <= 3.0 && q.IrregularVertices <= 0.05 && q.AlignmentP90 <= 10.0,
        name << ": alignment " << q.AlignmentMedian << " / " << q.AlignmentP90 << ", irregular "
             << q.IrregularVertices);
    }
    AQM_CHECK(q.IrregularVertices <= 0.11, name << ": irregular " << q.IrregularVertices);

    // The topological clean-up (triangle moves) leaves fewer irregular vertices than none
    // (BenchmarkMesher: 0.7 to 1.0 points fewer on every case but the boundary layer, 0.1 there),
    // both without the repair of the lattice's defects that follows them (it repairs more of what
    // the moves leave: fig11 5.2% either way with it).
    {
      aqm::QuadMesherSettings settings;
      settings.RepairDefects = false;
      const aqm::QuadMesh with = aqm::MeshQuads(*pb.Dom, *pb.Field, settings);
      const aqm::MeshQuality wq = aqm::ComputeMeshQuality(with.Mesh, *pb.Field);
      settings.ValenceCost = 0.0;
      const aqm::QuadMesh other = aqm::MeshQuads(*pb.Dom, *pb.Field, settings);
      const aqm::MeshQuality oq = aqm::ComputeMeshQuality(other.Mesh, *pb.Field);
      // Strictly fewer but on the boundary layer (0% either way: grown from its wall, it leaves no
      // triangle; the ramp 1.1% against 1.3%, 0.97% against 0.92% before its top corner was
      // limited).
      const bool fewer = name == "boundary_layer.vtp" ? wq.IrregularVertices <= oq.IrregularVertices
                                                      : wq.IrregularVertices < oq.IrregularVertices;
      AQM_CHECK(fewer,
        name << ": irregular " << wq.IrregularVertices << " with the triangle moves, "
             << oq.IrregularVertices << " without");
      AQM_CHECK(aqm::CheckMesh(other.Mesh, pb.Dom.get(), 30.0).Valid(),
        name << ": valid without the triangle moves");
    }

    // Without the global alignment solve (it runs after the edge-length repair), both without the
    // repair of the alignment's count that follows it: the solve takes no median more than 0.3
    // degrees higher nor a 90th percentile more than 2 higher (they fall by up to 4.6 and 6
    // degrees; the cylinder's median rises 0.2 as its 90th percentile falls 1.0), and lowers the
    // mean of the medians.
    aqm::QuadMesherSettings solveOnly, noGlobal;
    solveOnly.RepairAlignment = noGlobal.RepairAlignment = false;
    noGlobal.Alignment.Global.Enabled = false;
    const aqm::QuadMesh solved = aqm::MeshQuads(*pb.Dom, *pb.Field, solveOnly);
    const aqm::QuadMesh local = aqm::MeshQuads(*pb.Dom, *pb.Field, noGlobal);
    const aqm::MeshQuality sq = aqm::ComputeMeshQuality(solved.Mesh, *pb.Field);
    const aqm::MeshQuality lq = aqm::ComputeMeshQuality(local.Mesh, *pb.Field);
    AQM_CHECK(
      sq.AlignmentMedian <= lq.AlignmentMedian + 0.3 && sq.AlignmentP90 <= lq.AlignmentP90 + 2.0,
      name << ": alignment " << sq.AlignmentMedian << " / " << sq.AlignmentP90
           << " with the global solve, " << lq.AlignmentMedian << " / " << lq.AlignmentP90
           << " without");
    mediansWith += sq.AlignmentMedian;
    mediansWithout += lq.AlignmentMedian;

    // The repair of the alignment's count moves no edge within the 90th percentile at its start
    // further off than it was or than 10 degrees (those beyond it may go further off): a 90th
    // percentile past 10 degrees can only fall, one within stays within (here with the rotations
    // at poor quads after the repair); no median rises by more than 0.3 degrees.
    AQM_CHECK(q.AlignmentP90 <= std::max(sq.AlignmentP90, 10.0) + 1e-9 &&
        q.AlignmentMedian <= sq.AlignmentMedian + 0.3,
      name << ": alignment " << q.AlignmentMedian << " / " << q.AlignmentP90
           << " with the count's repair, " << sq.AlignmentMedian << " / " << sq.AlignmentP90
           << " without");

    // The edge-length repair puts more edges in the metric band than none (BenchmarkMesher: +0.015
    // on fig10 to +0.038 on fig11), and its mesh is valid; the boundary layer, grown from its
    // wall, has every edge in the band either way. Both without the global solve.
    {
      aqm::QuadMesherSettings settings = noGlobal;
      settings.RepairEdgeLengths = false;
      const aqm::QuadMesh other = aqm::MeshQuads(*pb.Dom, *pb.Field, settings);
      const aqm::MeshQuality oq = aqm::ComputeMeshQuality(other.Mesh, *pb.Field);
      AQM_CHECK(lq.EdgesInBand > oq.EdgesInBand || (lq.EdgesInBand == 1.0 && oq.EdgesInBand == 1.0),
        name << ": in band " << lq.EdgesInBand << " with the length repair, " << oq.EdgesInBand
             << " without");
    }

    // Other settings give valid meshes too: augmenting paths on, the alignment sweeps off.
    for (const auto& [augment, align] : { std::pair<int, int>{ 3, 5 }, { 0, 0 } })
    {
      aqm::QuadMesherSettings settings;
      settings.AugmentDepth = augment;
      settings.Alignment.Sweeps = align;
      const aqm::QuadMesh other = aqm::MeshQuads(*pb.Dom, *pb.Field, settings);
      const aqm::MeshValidity ov = aqm::CheckMesh(other.Mesh, pb.Dom.get(), 30.0);
      AQM_CHECK(ov.Valid() && other.Mesh.Triangles.empty(),
        name << " (augment " << augment << ", align " << align << "): " << ov.Describe());
    }
  }
  AQM_CHECK(mediansWith < mediansWithout - 1.0,
    "the global alignment solve lowers the alignment medians: their sum "
      << mediansWith << " with it, " << mediansWithout << " without");
}

// TestQuadMesher DATA [cases|settings]: the bundled cases, or everything else (the filter's
// settings, other seeds and sizes, hard domains); both without a part. ctest runs the two parts as
// two tests (28 s and 35 s alone), which it can run side by side.
int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    return 2;
  }
  const std::string part = argc > 2 ? argv[2] : "";
  if (part != "" && part != "cases" && part != "settings")
  {
    std::cerr << "usage: TestQuadMesher DATA [cases|settings]\n";
    return 2;
  }
  if (part != "settings")
  {
    BundledCases(argv[1]);
  }
  if (part == "cases")
  {
    return aqmtest::Finish("TestQuadMesher cases");
  }
  ConversionProperties(argv[1]);
  OtherSeedsAndSizes(argv[1]);
  GlobalAlignmentRepair(argv[1]);
  GlobalSliding(argv[1]);
  GlobalWindow(argv[1]);
  SpikyMetric(argv[1]);
  LeftoverRecut(argv[1]);
  PhaseInitial(argv[1]);
  // A sweep of sizes on the unit square (a population control right before the last step once read
  // stale neighbour lists and crashed at one of these sizes): every mesh valid, the count as asked.
  const aqm::Domain square({ { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } } });
  for (int quads : { 50, 100, 200, 300, 500, 700, 1000, 1500, 2000, 3000, 5000 })
  {
    const double h = std::sqrt(1.0 / (3.0 * quads)), a = 20.0 * M_PI / 180.0;
    const aqm::UniformMetricField field(
      aqm::FromDirectionSizeAspect({ -std::sin(a), std::cos(a) }, h, 3.0));
    const aqm::QuadMesh result = aqm::MeshQuads(square, field, aqm::QuadMesherSettings());
    const aqm::MeshValidity v = aqm::CheckMesh(result.Mesh, &square, 30.0);
    AQM_CHECK(v.Valid(), quads << " quads asked: " << v.Describe());
    const double n = static_cast<double>(result.Mesh.Quads.size());
    AQM_CHECK(n >= 0.85 * quads && n <= 1.15 * quads, quads << " quads asked, " << n << " made");
  }
  // The validity check's area: a ring of eight quads around a square hole is valid; the same ring
  // with a ninth quad filling the hole has every other property (manifold, oriented, boundary
  // nodes on the input; no corners with a feature angle of 95 degrees, as for a round hole) but
  // covers the hole, and the area says so.
  {
    const aqm::Domain ring(
      { { { 0, 0 }, { 3, 0 }, { 3, 3 }, { 0, 3 } }, { { 1, 1 }, { 1, 2 }, { 2, 2 }, { 2, 1 } } });
    aqm::MixedMesh m = UnitGrid(3);
    const std::array<int, 4> centre = m.Quads[4];
    m.Quads.erase(m.Quads.begin() + 4);
    const aqm::MeshValidity ok = aqm::CheckMesh(m, &ring, 95.0);
    AQM_CHECK(ok.Valid() && ok.AreaError() < 1e-12, "the ring is valid: " << ok.Describe());
    m.Quads.push_back(centre);
    const aqm::MeshValidity filled = aqm::CheckMesh(m, &ring, 95.0);
    AQM_CHECK(!filled.Valid() && filled.AreaError() > 1e-8 && filled.NotConvex == 0 &&
        filled.NonManifoldEdges == 0 && filled.MisorientedEdges == 0 &&
        filled.BoundaryOffDomain == 0 && filled.MissingCorners == 0,
      "the filled hole fails on its area alone: " << filled.Describe());
  }
  // Slivers on curved loops, whichever way the loops are stored: an annulus between two 32-gons
  // meshed by 8 quads on every fourth vertex (each boundary edge a chord over 4 segments), and a
  // triangle inscribed in a 360-gon whose one edge spans more than half the circle.
  for (const bool reversed : { false, true })
  {
    auto circle = [&](double r, int n, bool ccw)
    {
      std::vector<aqm::Vec2> l;
      for (int k = 0; k < n; ++k)
      {
        const double t = 2.0 * M_PI * k / n * (ccw != reversed ? 1.0 : -1.0);
        l.push_back({ r * std::cos(t), r * std::sin(t) });
      }
      return l;
    };
    const aqm::Domain annulus({ circle(2.0, 32, true), circle(1.0, 32, false) });
    aqm::MixedMesh m;
    for (int k = 0; k < 8; ++k)
    {
      const double t = 2.0 * M_PI * k / 8;
      m.Points.push_back({ 2.0 * std::cos(t), 2.0 * std::sin(t) });
      m.Points.push_back({ std::cos(t), std::sin(t) });
    }
    for (int k = 0; k < 8; ++k)
    {
      const int j = (k + 1) % 8;
      m.Quads.push_back({ { 2 * k + 1, 2 * k, 2 * j, 2 * j + 1 } });
    }
    const aqm::MeshValidity va = aqm::CheckMesh(m, &annulus, 95.0);
    AQM_CHECK(va.Valid() && va.AreaError() < 1e-12 && std::fabs(va.SliverArea) > 0.1,
      "annulus of chords (" << (reversed ? "reversed" : "as drawn") << "): " << va.Describe());
    const aqm::Domain disk({ circle(1.0, 360, true) });
    aqm::MixedMesh tri;
    for (double deg : { 0.0, 90.0, 170.0 })
    {
      tri.Points.push_back({ std::cos(deg * M_PI / 180.0), std::sin(deg * M_PI / 180.0) });
    }
    tri.Triangles.push_back({ { 0, 1, 2 } });
    const aqm::MeshValidity vt = aqm::CheckMesh(tri, &disk, 95.0);
    AQM_CHECK(vt.Valid() && vt.AreaError() < 1e-12,
      "triangle inscribed in a circle (" << (reversed ? "reversed" : "as drawn")
                                         << "): " << vt.Describe());
  }
  // The advice on elements that are not convex: given when most of them lie within two rows of
  // the boundary (the thin cells on a curved wall), not for a fold inside. An 8 x 8 grid of quads
  // on [0,8]^2.
  {
    const aqm::Domain box({ { { 0, 0 }, { 8, 0 }, { 8, 8 }, { 0, 8 } } });
    const aqm::MixedMesh grid = UnitGrid(8);
    aqm::MixedMesh inside = grid, atWall = grid;
    inside.Points[40] = { 4.9, 4.9 }; // the centre node, three rows from the boundary
    atWall.Points[10] = { 0.2, 0.2 }; // a node of a corner quad, pushed into the corner
    const aqm::MeshValidity vi = aqm::CheckMesh(inside, &box, 30.0),
                            vw = aqm::CheckMesh(atWall, &box, 30.0);
    AQM_CHECK(vi.NotConvex > 0 && vi.NotConvexAtBoundary == 0 && vi.Advice().empty(),
      "a fold inside gets no boundary advice: " << vi.Describe());
    AQM_CHECK(vw.NotConvex > 0 && 2 * vw.NotConvexAtBoundary >= vw.NotConvex &&
        vw.Advice().find("curved boundary") != std::string::npos,
      "quads folded at the boundary get the advice: " << vw.Describe());
  }
  HardDomains();
  WallResolvedLayer();
  return aqmtest::Finish("TestQuadMesher");
}
