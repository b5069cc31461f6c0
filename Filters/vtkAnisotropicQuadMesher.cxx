#include "vtkAnisotropicQuadMesher.h"

#include "Core/aqmError.h"
#include "Core/aqmMeshCheck.h"
#include "Core/aqmMeshQuality.h"
#include "Core/aqmPackingStats.h"
#include "Core/aqmQuadMesher.h"
#include "aqmVTKInput.h"
#include "vtkQuadMeshQuality.h"

#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkAnisotropicQuadMesher);

vtkAnisotropicQuadMesher::vtkAnisotropicQuadMesher()
{
  this->SetNumberOfOutputPorts(2);
}

vtkAnisotropicQuadMesher::~vtkAnisotropicQuadMesher() = default;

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
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* packed = vtkPolyData::GetData(outputVector, 1);
  mesh->Initialize();
  packed->Initialize();
  try
  {
    this->SetProgressText("Reading the domain and the metric");
    const aqm::Problem pb = aqm::ReadProblem(input, this->GetMetricOptions());
    aqm::QuadMesherSettings settings;
    settings.Packing = this->GetPackerSettings();
    settings.Mode = static_cast<aqm::OutputMode>(this->OutputMode);
    this->SetProgressText("Packing, triangulating and converting to quads");
    const aqm::QuadMesh result = aqm::MeshQuads(*pb.Dom, *pb.Field, settings);
    const aqm::MeshValidity validity =
      aqm::CheckMesh(result.Mesh, pb.Dom.get(), this->FeatureAngle);
    if (!validity.Valid())
    {
      throw aqm::InputError("the mesh failed the validity check: " + validity.Describe());
    }

    // Port 0: the mesh, back in world coordinates, with the metric at its points.
    const auto& m = result.Mesh;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(m.Points.size()));
    vtkNew<vtkDoubleArray> metric;
    metric->SetName("Metric");
    metric->SetNumberOfComponents(9);
    metric->SetNumberOfTuples(static_cast<vtkIdType>(m.Points.size()));
    const double toWorld = 1.0 / (pb.Scale * pb.Scale);
    for (size_t i = 0; i < m.Points.size(); ++i)
    {
      const aqm::Vec2 p = pb.ToWorld(m.Points[i]);
      points->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, pb.Z);
      const aqm::Metric t = pb.Field->At(m.Points[i]) * toWorld;
      const double tuple[9] = { t.xx, t.xy, 0.0, t.xy, t.yy, 0.0, 0.0, 0.0, 1.0 };
      metric->SetTuple(static_cast<vtkIdType>(i), tuple);
    }
    mesh->SetPoints(points);
    mesh->Allocate(static_cast<vtkIdType>(m.Quads.size() + m.Triangles.size()));
    for (const auto& q : m.Quads)
    {
      const vtkIdType ids[4] = { q[0], q[1], q[2], q[3] };
      mesh->InsertNextCell(VTK_QUAD, 4, ids);
    }
    for (const auto& t : m.Triangles)
    {
      const vtkIdType ids[3] = { t[0], t[1], t[2] };
      mesh->InsertNextCell(VTK_TRIANGLE, 3, ids);
    }
    mesh->GetPointData()->AddArray(metric);
    std::vector<aqm::Metric> internalMetrics(m.Points.size());
    for (size_t i = 0; i < m.Points.size(); ++i)
    {
      internalMetrics[i] = pb.Field->At(m.Points[i]);
    }
    aqm::AddQualityArrays(mesh, aqm::ComputeMeshQuality(m, internalMetrics));
    mesh->GetPointData()->SetActiveTensors("Metric");
    vtkNew<vtkStringArray> check;
    check->SetName("MeshValidity");
    check->InsertNextValue(validity.Describe());
    mesh->GetFieldData()->AddArray(check);

    // Port 1: the packed cells.
    this->WritePacking(packed, pb, result.Packing,
      aqm::ComputePackingStatistics(*pb.Dom, *pb.Field, result.Packing, this->FeatureAngle));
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

void vtkAnisotropicQuadMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputMode: " << this->OutputMode << "\n";
}
