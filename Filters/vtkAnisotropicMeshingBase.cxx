#include "vtkAnisotropicMeshingBase.h"

#include "Core/aqmError.h"
#include "Core/aqmPackingStats.h"
#include "Core/aqmRectanglePacker.h"
#include "aqmVTKInput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <sstream>
#include <string>
#include <utility>

vtkAnisotropicMeshingBase::vtkAnisotropicMeshingBase()
{
  this->SetNumberOfInputPorts(1);
}

vtkAnisotropicMeshingBase::~vtkAnisotropicMeshingBase()
{
  this->SetTensorArray(nullptr);
  this->SetDirectionArray(nullptr);
  this->SetSizeArray(nullptr);
  this->SetAspectRatioArray(nullptr);
}

int vtkAnisotropicMeshingBase::FillInputPortInformation(int, vtkInformation* info)
{
  // Any dataset: polygonal data as it is, the others' cells read as polygonal (aqm::AsPolyData),
  // so that the mesher's own output or a solution's unstructured grid can be meshed again.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

vtkTypeBool vtkAnisotropicMeshingBase::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

void vtkAnisotropicMeshingBase::CheckProperties() const
{
  const std::pair<const char*, double> values[] = { { "UniformSize", this->UniformSize },
    { "UniformAspectRatio", this->UniformAspectRatio }, { "UniformAngle", this->UniformAngle },
    { "SizeScale", this->SizeScale }, { "FeatureAngle", this->FeatureAngle },
    { "MaximumBoundaryTurn", this->MaximumBoundaryTurn },
    { "BoundarySagittaRatio", this->BoundarySagittaRatio } };
  for (const auto& v : values)
  {
    if (std::isnan(v.second))
    {
      throw aqm::InputError(std::string(v.first) + " is not a number (NaN)");
    }
  }
}

aqm::MetricOptions vtkAnisotropicMeshingBase::GetMetricOptions() const
{
  aqm::MetricOptions options = aqm::MakeMetricOptions(this->MetricMode, this->TensorArray,
    this->DirectionArray, this->SizeArray, this->AspectRatioArray, this->UniformSize,
    this->UniformAspectRatio, this->UniformAngle, this->SizeScale);
  options.SagittaRatio = this->BoundarySagittaRatio;
  options.FeatureAngle = this->CornerAngle();
  options.OrientIsotropic = this->OrientIsotropicRegions;
  options.InterpolateScattered = this->InterpolateScatteredMetric;
  for (const double* t : { this->PeriodicTranslation1, this->PeriodicTranslation2 })
  {
    if (t[0] != 0.0 || t[1] != 0.0)
    {
      options.PeriodicTranslations.push_back({ t[0], t[1] });
    }
  }
  if (this->PeriodicRotation[2] != 0.0)
  {
    options.PeriodicRotations.push_back(
      { this->PeriodicRotation[0], this->PeriodicRotation[1], this->PeriodicRotation[2] });
  }
  return options;
}

aqm::RectanglePackerSettings vtkAnisotropicMeshingBase::GetPackerSettings()
{
  aqm::RectanglePackerSettings settings;
  settings.FeatureAngle = this->CornerAngle();
  settings.MaximumBoundaryTurn = this->MaximumBoundaryTurn;
  settings.MaximumNodes = static_cast<double>(this->MaximumNumberOfNodes);
  settings.Packing.MaximumIterations = this->MaximumNumberOfIterations;
  settings.Packing.Seed = this->Seed;
  settings.Packing.Initial = static_cast<aqm::InitialConfiguration>(this->InitialConfiguration);
  settings.Packing.Progress = [this](double f)
  {
    this->UpdateProgress(f);
    return !this->GetAbortExecute();
  };
  return settings;
}

void vtkAnisotropicMeshingBase::AddMetricReports(vtkDataObject* output, const aqm::Problem& pb)
{
  std::ostringstream o;
  o << "{\"LimitedVertices\": " << pb.CurvatureLimit.LimitedVertices
    << ", \"SmallestRatio\": " << pb.CurvatureLimit.SmallestRatio
    << ", \"SagittaRatio\": " << pb.CurvatureLimit.SagittaRatio << "}";
  aqm::AddFieldString(output, "CurvatureLimit", o.str());
  std::ostringstream x;
  x << "{\"GridNodes\": " << pb.CrossField.GridNodes
    << ", \"IsotropicNodes\": " << pb.CrossField.IsotropicNodes
    << ", \"Iterations\": " << pb.CrossField.Iterations << "}";
  aqm::AddFieldString(output, "CrossField", x.str());
  const aqm::MetricTurnReport& t = pb.MetricTurn;
  const aqm::Vec2 at = pb.ToWorld(t.MaxAt);
  std::ostringstream turn;
  turn << "{\"Samples\": " << t.Samples << ", \"DomainSamples\": " << t.DomainSamples
       << ", \"Median\": " << t.Median << ", \"P90\": " << t.P90 << ", \"Max\": " << t.Max
       << ", \"MaxAt\": [" << at.x << ", " << at.y << "], \"ShareAbove\": " << t.ShareAbove
       << ", \"PoorTurn\": " << t.PoorTurn << ", \"WarnShare\": " << t.WarnShare
       << ", \"Warn\": " << (t.Warn ? "true" : "false") << "}";
  aqm::AddFieldString(output, "MetricTurn", turn.str());
}

void vtkAnisotropicMeshingBase::WarnOfMetricTurn(const aqm::Problem& pb)
{
  const aqm::MetricTurnReport& t = pb.MetricTurn;
  if (t.Warn)
  {
    const aqm::Vec2 at = pb.ToWorld(t.MaxAt);
    std::ostringstream o;
    o.precision(2);
    o << "the metric's long side turns by more than " << t.PoorTurn
      << " radians over one cell's length on " << std::lround(100.0 * t.ShareAbove)
      << "% of the area where its aspect ratio is 2 or more (median " << t.Median << ", largest "
      << t.Max;
    o.precision(6);
    o << " at (" << at.x << ", " << at.y << "))";
    vtkWarningMacro(<< o.str()
                    << ": rows of cells that long cannot follow it, expect edges outside the "
                       "metric band and poorly shaped quads there (a smaller size scale or a "
                       "smoother direction field help; field data \"MetricTurn\")");
  }
}

void vtkAnisotropicMeshingBase::WritePacking(vtkPolyData* output, const aqm::Problem& pb,
  const aqm::RectanglePacking& packing, const aqm::PackingStatistics& stats) const
{
  vtkAnisotropicMeshingBase::AddMetricReports(output, pb);
  const auto& nodes = packing.Nodes;
  const vtkIdType n = static_cast<vtkIdType>(nodes.X.size());
  // Points: the n centres, then four corners per node; cells: the n vertices, then the
  // rectangles. Every array is sized first and filled in place.
  const bool rectangles = this->OutputRectangles;
  const vtkIdType np = rectangles ? 5 * n : n, nc = rectangles ? 2 * n : n;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  double* xyz = vtkDoubleArray::SafeDownCast(points->GetData())->GetPointer(0);
  vtkNew<vtkDoubleArray> size, aspect;
  vtkNew<vtkIntArray> kind, cellKind, cellType;
  size->SetName("Size");
  aspect->SetName("AspectRatio");
  kind->SetName("Kind");
  cellKind->SetName("Kind");
  cellType->SetName("CellType");
  size->SetNumberOfValues(np);
  aspect->SetNumberOfValues(np);
  kind->SetNumberOfValues(np);
  cellKind->SetNumberOfValues(nc);
  cellType->SetNumberOfValues(nc);
  vtkNew<vtkIdTypeArray> vertOffsets, vertIds, polyOffsets, polyIds;
  vertOffsets->SetNumberOfValues(n + 1);
  vertIds->SetNumberOfValues(n);
  polyOffsets->SetNumberOfValues(rectangles ? n + 1 : 1);
  polyIds->SetNumberOfValues(rectangles ? 4 * n : 0);
  polyOffsets->SetValue(0, 0);
  auto setPoint = [&](vtkIdType id, aqm::Vec2 x, vtkIdType i)
  {
    const aqm::Vec2 p = pb.ToWorld(x);
    xyz[3 * id] = p.x;
    xyz[3 * id + 1] = p.y;
    xyz[3 * id + 2] = pb.Z;
    size->SetValue(id, nodes.Frames[i].h2 * pb.Scale);
    aspect->SetValue(id, nodes.Frames[i].Aspect());
    kind->SetValue(id, nodes.Kind[i]);
  };
  const double sx[4] = { -0.5, 0.5, 0.5, -0.5 }, sy[4] = { -0.5, -0.5, 0.5, 0.5 };
  for (vtkIdType i = 0; i < n; ++i)
  {
    setPoint(i, nodes.X[i], i);
    vertOffsets->SetValue(i, i);
    vertIds->SetValue(i, i);
    cellKind->SetValue(i, nodes.Kind[i]);
    cellType->SetValue(i, 1);
    if (rectangles)
    {
      const aqm::Frame& f = nodes.Frames[i];
      for (int k = 0; k < 4; ++k)
      {
        const vtkIdType id = n + 4 * i + k;
        setPoint(id, nodes.X[i] + f.FromUnit({ sx[k], sy[k] }), i);
        polyIds->SetValue(4 * i + k, id);
      }
      polyOffsets->SetValue(i + 1, 4 * (i + 1));
      cellKind->SetValue(n + i, nodes.Kind[i]);
      cellType->SetValue(n + i, 0);
    }
  }
  vertOffsets->SetValue(n, n);
  points->Modified();
  vtkNew<vtkCellArray> verts, polys;
  verts->SetData(vertOffsets, vertIds);
  polys->SetData(polyOffsets, polyIds);
  output->SetPoints(points);
  output->SetVerts(verts);
  output->SetPolys(polys);
  output->GetPointData()->AddArray(size);
  output->GetPointData()->AddArray(aspect);
  output->GetPointData()->AddArray(kind);
  output->GetCellData()->AddArray(cellKind);
  output->GetCellData()->AddArray(cellType);
  aqm::AddFieldString(output, "PackingStatistics", aqm::ToJson(stats));
  vtkNew<vtkDoubleArray> predicted;
  predicted->SetName("PredictedNodeCount");
  predicted->InsertNextValue(stats.PredictedCount);
  output->GetFieldData()->AddArray(predicted);
}

void vtkAnisotropicMeshingBase::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  aqm::PrintMetricOptions(os, indent, this->GetMetricOptions());
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "MaximumBoundaryTurn: " << this->MaximumBoundaryTurn << "\n";
  os << indent << "BoundarySagittaRatio: " << this->BoundarySagittaRatio << "\n";
  os << indent << "OrientIsotropicRegions: " << this->OrientIsotropicRegions << "\n";
  os << indent << "InterpolateScatteredMetric: " << this->InterpolateScatteredMetric << "\n";
  os << indent << "PeriodicTranslation1: (" << this->PeriodicTranslation1[0] << ", "
     << this->PeriodicTranslation1[1] << ")\n";
  os << indent << "PeriodicTranslation2: (" << this->PeriodicTranslation2[0] << ", "
     << this->PeriodicTranslation2[1] << ")\n";
  os << indent << "PeriodicRotation: (" << this->PeriodicRotation[0] << ", "
     << this->PeriodicRotation[1] << ", " << this->PeriodicRotation[2] << ")\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "MaximumNumberOfIterations: " << this->MaximumNumberOfIterations << "\n";
  os << indent << "MaximumNumberOfNodes: " << this->MaximumNumberOfNodes << "\n";
  os << indent << "InitialConfiguration: " << this->InitialConfiguration << "\n";
  os << indent << "OutputRectangles: " << this->OutputRectangles << "\n";
}
