#include "vtkRectanglePacking.h"

#include "Core/aqmError.h"
#include "Core/aqmPackingStats.h"
#include "Core/aqmRectanglePacker.h"
#include "aqmVTKInput.h"

#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

vtkStandardNewMacro(vtkRectanglePacking);

vtkRectanglePacking::vtkRectanglePacking()
{
  this->SetNumberOfOutputPorts(1);
}

vtkRectanglePacking::~vtkRectanglePacking() = default;

vtkPolyData* vtkRectanglePacking::GetOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(0));
}

int vtkRectanglePacking::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
  return 1;
}

int vtkRectanglePacking::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* data = vtkDataSet::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  try
  {
    this->CheckProperties();
    const vtkSmartPointer<vtkPolyData> input = aqm::AsPolyData(data);
    this->SetProgressText("Reading the domain and the metric");
    this->UpdateProgress(0.0);
    const aqm::Problem pb = aqm::ReadProblem(input, this->GetMetricOptions());
    this->WarnOfMetricTurn(pb);
    this->SetProgressText("Packing rectangular cells");
    const aqm::RectanglePacking packing =
      aqm::PackRectangles(*pb.Dom, *pb.Field, this->GetPackerSettings());
    this->WritePacking(output, pb, packing,
      aqm::ComputePackingStatistics(*pb.Dom, *pb.Field, packing, this->CornerAngle()));
  }
  catch (const aqm::Aborted&)
  {
    output->Initialize();
    return 1;
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro(<< e.what());
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkRectanglePacking::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
