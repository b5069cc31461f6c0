#include "vtkAnisotropicQuadMesher.h"

#include "Core/aqmBoundaryCurves.h"
#include "Core/aqmError.h"
#include "Core/aqmGmshWriter.h"
#include "Core/aqmMeshCheck.h"
#include "Core/aqmMeshQuality.h"
#include "Core/aqmPackingStats.h"
#include "Core/aqmPeriodic.h"
#include "Core/aqmQuadMesher.h"
#include "Core/aqmQuadraticCells.h"
#include "Core/aqmRegions.h"
#include "aqmVTKInput.h"
#include "vtkQuadMeshQuality.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

vtkStandardNewMacro(vtkAnisotropicQuadMesher);

namespace
{
/// The "BoundaryLoop" and "BoundaryCurve" point arrays. BoundaryLoop: 0 at interior points, k on
/// the k-th of the loops that the boundary edges (directed, the mesh on their left) make, numbered
/// as vtkGmshMeshWriter numbers its groups "boundary_k" (aqm::ChainBoundaryLoops; `xyz` the
/// output's points, 3 per point). BoundaryCurve: 0 at interior points, at a boundary point the
/// curve (the boundary between two corners, aqm::FindBoundaryCurves) of the boundary edge that
/// leaves it; `points` in the core's units, as `domain`. In `summary`, the curves as JSON: per
/// curve its number, its loop, its edges and its ends (the first node, at its first corner, and
/// the last; the same node for a loop that is one curve), in the output's coordinates.
std::array<vtkSmartPointer<vtkIntArray>, 2> BoundaryArrays(
  const std::vector<std::pair<int, int>>& boundaryEdges, const double* xyz, vtkIdType np,
  const std::vector<aqm::Vec2>& points, const aqm::Domain& domain, double featureAngle,
  std::string& summary)
{
  std::vector<int> next(static_cast<size_t>(np), -1);
  for (const auto& [from, to] : boundaryEdges)
  {
    if (next[from] >= 0)
    {
      // Not in a mesh that passed the validity check; said rather than chained wrongly.
      throw aqm::InputError("the mesh's boundary touches itself at point " + std::to_string(from));
    }
    next[from] = to;
  }
  const std::vector<aqm::BoundaryLoop> loops = aqm::ChainBoundaryLoops(next,
    [xyz](int i) {
      return std::array<double, 2>{ xyz[3 * i], xyz[3 * i + 1] };
    });
  const aqm::BoundaryCurves curves = aqm::FindBoundaryCurves(points, loops, domain, featureAngle);
  auto loop = vtkSmartPointer<vtkIntArray>::New();
  loop->SetName("BoundaryLoop");
  loop->SetNumberOfValues(np);
  loop->FillValue(0);
  for (size_t k = 0; k < loops.size(); ++k)
  {
    for (const int p : loops[k].Nodes)
    {
      loop->SetValue(p, static_cast<int>(k + 1));
    }
  }
  auto curve = vtkSmartPointer<vtkIntArray>::New();
  curve->SetName("BoundaryCurve");
  curve->SetNumberOfValues(np);
  for (vtkIdType p = 0; p < np; ++p)
  {
    curve->SetValue(p, curves.Curve[p]);
  }
  // Each curve's loop, edges and end nodes (a curve is one run of its loop's edges).
  std::vector<int> curveLoop(curves.Count + 1, 0), edges(curves.Count + 1, 0),
    from(curves.Count + 1, -1), to(curves.Count + 1, -1);
  for (size_t k = 0; k < loops.size(); ++k)
  {
    const std::vector<int>& nodes = loops[k].Nodes;
    const size_t n = nodes.size();
    for (size_t i = 0; i < n; ++i)
    {
      const int c = curves.Curve[nodes[i]], before = curves.Curve[nodes[(i + n - 1) % n]];
      curveLoop[c] = static_cast<int>(k + 1);
      ++edges[c];
      if (c != before || from[c] < 0)
      {
        from[c] = nodes[i];
      }
      if (c != curves.Curve[nodes[(i + 1) % n]])
      {
        to[c] = nodes[(i + 1) % n];
      }
    }
  }
  std::ostringstream json;
  json << std::setprecision(12) << "[";
  for (int c = 1; c <= curves.Count; ++c)
  {
    const int end = to[c] >= 0 ? to[c] : from[c];
    json << (c > 1 ? ", " : "") << "{\"Curve\": " << c << ", \"Loop\": " << curveLoop[c]
         << ", \"Edges\": " << edges[c] << ", \"From\": [" << xyz[3 * from[c]] << ", "
         << xyz[3 * from[c] + 1] << "], \"To\": [" << xyz[3 * end] << ", " << xyz[3 * end + 1]
         << "]}";
  }
  json << "]";
  summary = json.str();
  return { loop, curve };
}
}

vtkAnisotropicQuadMesher::vtkAnisotropicQuadMesher()
{
  this->SetNumberOfOutputPorts(2);
}

vtkAnisotropicQuadMesher::~vtkAnisotropicQuadMesher()
{
  this->SetRegionArray(nullptr);
}

vtkUnstructuredGrid* vtkAnisotropicQuadMesher::GetOutput()
{
  return vtkUnstructuredGrid::SafeDownCast(this->GetOutputDataObject(0));
}

vtkPolyData* vtkAnisotropicQuadMesher::GetPackedCells()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkAnisotropicQuadMesher::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkAnisotropicQuadMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* data = vtkDataSet::GetData(inputVector[0]);
  vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* packed = vtkPolyData::GetData(outputVector, 1);
  mesh->Initialize();
  packed->Initialize();
  try
  {
    this->CheckProperties();
    const vtkSmartPointer<vtkPolyData> input = aqm::AsPolyData(data);
    aqm::QuadMesherSettings settings;
    settings.Packing = this->GetPackerSettings();
    settings.Mode = static_cast<aqm::OutputMode>(this->OutputMode);
    settings.Score = static_cast<aqm::MergeScore>(this->MergeScore);
    settings.AugmentDepth = this->AugmentDepth;
    settings.ValenceCost = this->ValenceCost;
    settings.RecutTriangles = this->RecutTriangles;
    settings.RepairDefects = this->RepairDefects;
    settings.Alignment.Sweeps = this->AlignmentSweeps;
    settings.SmoothingIterations = this->SmoothingIterations;
    settings.SlideBoundary = this->SlideBoundary;
    settings.RepairEdgeLengths = this->RepairEdgeLengths;
    settings.RotatePoorQuads = this->RotatePoorQuads;
    settings.RepairAlignment = this->RepairAlignment;
    settings.Alignment.Global.Enabled = this->GlobalAlignment;
    settings.Alignment.Global.Polish = this->AlignmentPolish;
    settings.Alignment.Global.MaxNodes = static_cast<size_t>(this->GlobalAlignmentMaxNodes);
    settings.Alignment.Global.WindowRings = this->GlobalAlignmentWindowRings;
    // Progress on the main thread, stage by stage, and abort (an empty output, no error).
    settings.Progress = aqm::StageProgress(this);
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point t)
    { return std::chrono::duration<double>(Clock::now() - t).count(); };
    // A mesh whose only flaw is quads folded at the boundary (cells too long for a curved wall,
    // mostly where the metric's axes are oblique to it, which the limit's estimate from the sizes
    // along the wall and across it misses) is made again with the limit along curved walls
    // halved, up to three times (BoundarySagittaRatio 0.5 -> 0.25 -> 0.125 -> 0.0625), and a
    // warning says so. On 300 random inputs (TestRandomInputs 300 1) 9 were folded at 0.5, all
    // with aspect ratios of 20 or 40, and valid at 0.25 (6 before the packing's population control
    // measured pairs by both nodes' sizes; before the smoothing of a metric given at loop points
    // ignored isotropic points' directions, 7, of which 2 needed 0.125).
    aqm::MetricOptions metricOptions = this->GetMetricOptions();
    const std::string regionArray = aqm::FromProperty(this->RegionArray);
    metricOptions.RegionArray = aqm::IsNoArray(regionArray) ? std::string() : regionArray;
    aqm::Problem pb;
    aqm::QuadMesh result;
    std::vector<int> cellRegion;
    std::vector<char> onInterface; // with regions: folds at a curved interface are at a wall
    aqm::MeshValidity validity;
    std::vector<std::pair<int, int>> boundaryEdges;
    double checkSeconds = 0.0;
    const bool quadratic = this->OutputCellType != VTK_QUAD;
    aqm::QuadraticQuads second;
    bool quadraticFolds = false, quadraticRetry = false;
    for (int retry = 0;; ++retry)
    {
      this->SetProgressText("Reading the domain and the metric");
      this->UpdateProgress(0.0);
      pb = aqm::ReadProblem(input, metricOptions);
      if (pb.Regions.empty())
      {
        result = aqm::MeshQuads(*pb.Dom, *pb.Field, settings);
      }
      else
      {
        aqm::RegionMesh joined =
          aqm::MeshRegions(*pb.Dom, pb.Regions, *pb.Field, settings, pb.RegionLabels);
        result = std::move(joined.Mesh);
        cellRegion = std::move(joined.CellRegion);
        onInterface = std::move(joined.OnInterface);
      }
      auto t0 = Clock::now();
      this->SetProgressText("Checking the mesh");
      this->UpdateProgress(0.9);
      validity = aqm::CheckMesh(result.Mesh, pb.Dom.get(), this->CornerAngle(), &boundaryEdges,
        onInterface.empty() ? nullptr : &onInterface);
      // Second-order cells: the nodes at the edges' middles (and the centres), after the
      // corners. Folded ones (curved sides bulging far into thin cells) are mended as folded
      // quads are, with the limit along curved walls halved.
      if (validity.Valid() && quadratic)
      {
        second = aqm::MakeQuadraticQuads(result.Mesh, *pb.Dom,
          this->OutputCellType == VTK_BIQUADRATIC_QUAD, cellRegion.empty() ? nullptr : &pb.Regions,
          cellRegion.empty() ? nullptr : &cellRegion);
        quadraticFolds = second.FoldedCells > 0;
      }
      checkSeconds += since(t0);
      const bool folds = validity.Valid() ? quadraticFolds : validity.FoldsAtBoundary();
      if (!folds || !(metricOptions.SagittaRatio > 0.0) || retry == MaximumCurvatureRetries)
      {
        break;
      }
      quadraticRetry = quadraticRetry || validity.Valid();
      metricOptions.SagittaRatio *= 0.5;
    }
    if (this->GetAbortExecute())
    {
      throw aqm::Aborted();
    }
    // Its areas in the input's units (the check ran in the core's, the bounding box's diagonal
    // 1); what is valid does not change with them.
    const double areaScale = pb.Scale * pb.Scale;
    validity.Area *= areaScale;
    validity.DomainArea *= areaScale;
    validity.SliverArea *= areaScale;
    // Before a failed check's error too: a metric turning too fast is a likely cause.
    this->WarnOfMetricTurn(pb);
    if (!validity.Valid())
    {
      const std::string advice = validity.Advice();
      throw aqm::InputError("the mesh failed the validity check: " + validity.Describe() +
        (advice.empty() ? "" : "; " + advice));
    }
    if (metricOptions.SagittaRatio != this->BoundarySagittaRatio)
    {
      vtkWarningMacro(<< "with BoundarySagittaRatio " << this->BoundarySagittaRatio
                      << (quadraticRetry ? " quadratic cells" : " quads")
                      << " folded at the boundary (cells too long for a curved wall); "
                         "meshed with the limit along curved walls at "
                      << metricOptions.SagittaRatio << " instead");
    }

    // Port 0: the mesh, back in world coordinates, with the metric at its points.
    auto t0 = Clock::now();
    this->SetProgressText("Measuring the mesh and building the outputs");
    this->UpdateProgress(0.92);
    const auto& m = result.Mesh;
    if (quadraticFolds)
    {
      throw aqm::InputError(std::to_string(second.FoldedCells) +
        " quadratic cells fold (their Jacobian is not positive everywhere): curved sides bulge "
        "too far into thin cells; lower BoundarySagittaRatio (now " +
        std::to_string(metricOptions.SagittaRatio) + ") or output linear cells");
    }
    const std::vector<aqm::Vec2>& outPoints = quadratic ? second.Points : m.Points;
    const vtkIdType np = static_cast<vtkIdType>(outPoints.size());
    const vtkIdType corners = static_cast<vtkIdType>(m.Points.size());
    // Periodic boundaries: each image point's source (an error if a point has no partner).
    const std::vector<int> periodicSource = pb.Dom->GetPeriodic().empty()
      ? std::vector<int>()
      : aqm::PeriodicSources(*pb.Dom, outPoints, [&](aqm::Vec2 p) { return pb.ToWorld(p); });
    // The metric at every point, once (in parallel), and the quality first: its temporaries are
    // gone before the output arrays exist (a lower peak of memory).
    std::vector<aqm::Metric> internalMetrics(outPoints.size());
    vtkSMPTools::For(0, np,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          internalMetrics[i] = pb.Field->At(outPoints[i]);
        }
      });
    aqm::MeshQuality quality = aqm::ComputeMeshQuality(m, internalMetrics);

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(np);
    vtkNew<vtkDoubleArray> metric;
    metric->SetName("Metric");
    metric->SetNumberOfComponents(9);
    metric->SetNumberOfTuples(np);
    const double toWorld = 1.0 / (pb.Scale * pb.Scale);
    // Raw pointers: the threads write disjoint tuples of preallocated arrays.
    double* xyz = vtkDoubleArray::SafeDownCast(points->GetData())->GetPointer(0);
    double* tensors = metric->GetPointer(0);
    vtkSMPTools::For(0, np,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          const aqm::Vec2 p = pb.ToWorld(outPoints[i]);
          xyz[3 * i] = p.x;
          xyz[3 * i + 1] = p.y;
          xyz[3 * i + 2] = pb.Z;
          aqm::MetricToTensor9(internalMetrics[i] * toWorld, tensors + 9 * i);
        }
      });
    std::vector<aqm::Metric>().swap(internalMetrics);
    points->Modified();
    metric->Modified();
    mesh->SetPoints(points);
    // Cells: one connectivity array, offsets and types, built directly.
    const vtkIdType nq = static_cast<vtkIdType>(m.Quads.size()),
                    nt = static_cast<vtkIdType>(m.Triangles.size());
    const int quadSize = this->OutputCellType == VTK_QUADRATIC_QUAD ? 8
      : this->OutputCellType == VTK_BIQUADRATIC_QUAD                ? 9
                                                                    : 4;
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfValues(nq + nt + 1);
    connectivity->SetNumberOfValues(quadSize * nq + 3 * nt);
    vtkNew<vtkUnsignedCharArray> types;
    types->SetNumberOfValues(nq + nt);
    for (vtkIdType c = 0; c < nq; ++c)
    {
      offsets->SetValue(c, quadSize * c);
      for (int k = 0; k < quadSize; ++k)
      {
        connectivity->SetValue(quadSize * c + k, quadratic ? second.Quads[c][k] : m.Quads[c][k]);
      }
      types->SetValue(c, this->OutputCellType);
    }
    for (vtkIdType c = 0; c < nt; ++c)
    {
      offsets->SetValue(nq + c, quadSize * nq + 3 * c);
      for (int k = 0; k < 3; ++k)
      {
        connectivity->SetValue(quadSize * nq + 3 * c + k, m.Triangles[c][k]);
      }
      types->SetValue(nq + c, VTK_TRIANGLE);
    }
    offsets->SetValue(nq + nt, quadSize * nq + 3 * nt);
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, connectivity);
    mesh->SetCells(types, cells);
    mesh->GetPointData()->AddArray(metric);
    std::string curveSummary;
    for (const auto& array : BoundaryArrays(
           boundaryEdges, xyz, corners, m.Points, *pb.Dom, this->CornerAngle(), curveSummary))
    {
      // A new node of a boundary edge takes the edge's loop and curve (those of its first point,
      // whose next edge it is); the others are inside.
      array->SetNumberOfValues(np);
      for (vtkIdType i = corners; i < np; ++i)
      {
        const size_t k = static_cast<size_t>(i - corners);
        array->SetValue(i, second.OnBoundary[k] ? array->GetValue(second.NewNodes[k].first) : 0);
      }
      mesh->GetPointData()->AddArray(array);
    }
    if (!periodicSource.empty())
    {
      vtkNew<vtkIntArray> source;
      source->SetName("PeriodicSource");
      source->SetNumberOfValues(np);
      vtkIdType pairs = 0;
      for (vtkIdType i = 0; i < np; ++i)
      {
        source->SetValue(i, periodicSource[i]);
        pairs += periodicSource[i] >= 0;
      }
      mesh->GetPointData()->AddArray(source);
      aqm::AddFieldString(mesh, "Periodic",
        "{\"Curves\": " + std::to_string(pb.Dom->GetPeriodic().size()) +
          ", \"Points\": " + std::to_string(pairs) + "}");
    }
    second = aqm::QuadraticQuads(); // its points, cells and labels are in the output now
    aqm::AddQualityArrays(mesh, std::move(quality));
    if (!cellRegion.empty())
    {
      vtkNew<vtkIntArray> region;
      region->SetName("Region");
      region->SetNumberOfValues(static_cast<vtkIdType>(cellRegion.size()));
      for (size_t c = 0; c < cellRegion.size(); ++c)
      {
        region->SetValue(static_cast<vtkIdType>(c), pb.RegionLabels[cellRegion[c]]);
      }
      mesh->GetCellData()->AddArray(region);
    }
    mesh->GetPointData()->SetActiveTensors("Metric");
    aqm::AddFieldString(mesh, "MeshValidity", validity.Describe());
    aqm::AddFieldString(mesh, "BoundaryCurves", curveSummary);
    vtkAnisotropicMeshingBase::AddMetricReports(mesh, pb);

    // Port 1: the packed cells.
    this->WritePacking(packed, pb, result.Packing,
      aqm::ComputePackingStatistics(*pb.Dom, *pb.Field, result.Packing, this->CornerAngle()));
    const double outputSeconds = since(t0);

    // Time per stage, seconds.
    std::ostringstream timings;
    timings << "{\"Packing\": " << result.PackSeconds
            << ", \"Triangulation\": " << result.TriangulateSeconds
            << ", \"Merge\": " << result.MergeSeconds << ", \"Split\": " << result.SplitSeconds
            << ", \"Smoothing\": " << result.SmoothSeconds << ", \"Check\": " << checkSeconds
            << ", \"QualityAndOutputs\": " << outputSeconds << "}";
    aqm::AddFieldString(mesh, "Timings", timings.str());
    aqm::AddFieldString(mesh, "GlobalAlignment", result.GlobalAlignment.ToJson());
    aqm::AddFieldString(mesh, "DefectRepair", result.Defects.ToJson());
    aqm::AddFieldString(mesh, "CleanUp",
      "{\"Recuts\": " + std::to_string(result.Recuts) +
        ", \"Rotations\": " + std::to_string(result.Rotations) +
        ", \"AlignmentMoves\": " + std::to_string(result.AlignmentMoves) + "}");
  }
  catch (const aqm::Aborted&)
  {
    mesh->Initialize();
    packed->Initialize();
    return 1;
  }
  catch (const std::exception& e)
  {
    mesh->Initialize();
    packed->Initialize();
    vtkErrorMacro(<< e.what());
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkAnisotropicQuadMesher::CheckProperties() const
{
  this->Superclass::CheckProperties();
  if (std::isnan(this->ValenceCost))
  {
    throw aqm::InputError("ValenceCost is not a number (NaN)");
  }
  if (this->OutputCellType != VTK_QUAD && this->OutputCellType != VTK_QUADRATIC_QUAD &&
    this->OutputCellType != VTK_BIQUADRATIC_QUAD)
  {
    throw aqm::InputError("OutputCellType " + std::to_string(this->OutputCellType) +
      " is none of VTK_QUAD (9), VTK_QUADRATIC_QUAD (23), VTK_BIQUADRATIC_QUAD (28)");
  }
  if (this->OutputCellType != VTK_QUAD && this->OutputMode != ALL_QUAD)
  {
    throw aqm::InputError("quadratic cells (OutputCellType " +
      std::to_string(this->OutputCellType) + ") are made in the ALL_QUAD output mode only");
  }
}

void vtkAnisotropicQuadMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputMode: " << this->OutputMode << "\n";
  os << indent << "OutputCellType: " << this->OutputCellType << "\n";
  os << indent << "RegionArray: " << (this->RegionArray ? this->RegionArray : "(none)") << "\n";
  os << indent << "MergeScore: " << this->MergeScore << "\n";
  os << indent << "AugmentDepth: " << this->AugmentDepth << "\n";
  os << indent << "ValenceCost: " << this->ValenceCost << "\n";
  os << indent << "RecutTriangles: " << this->RecutTriangles << "\n";
  os << indent << "RepairDefects: " << this->RepairDefects << "\n";
  os << indent << "AlignmentSweeps: " << this->AlignmentSweeps << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "SlideBoundary: " << this->SlideBoundary << "\n";
  os << indent << "RepairEdgeLengths: " << this->RepairEdgeLengths << "\n";
  os << indent << "RotatePoorQuads: " << this->RotatePoorQuads << "\n";
  os << indent << "RepairAlignment: " << this->RepairAlignment << "\n";
  os << indent << "GlobalAlignment: " << this->GlobalAlignment << "\n";
  os << indent << "AlignmentPolish: " << this->AlignmentPolish << "\n";
  os << indent << "GlobalAlignmentMaxNodes: " << this->GlobalAlignmentMaxNodes << "\n";
  os << indent << "GlobalAlignmentWindowRings: " << this->GlobalAlignmentWindowRings << "\n";
}
