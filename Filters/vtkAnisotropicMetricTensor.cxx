#include "vtkAnisotropicMetricTensor.h"

#include "Core/aqmError.h"
#include "aqmVTKInput.h"

#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkAnisotropicMetricTensor);

vtkAnisotropicMetricTensor::vtkAnisotropicMetricTensor()
{
  this->SetOutputArrayName("Metric");
  this->SetEllipseArrayName("MetricEllipse");
}

vtkAnisotropicMetricTensor::~vtkAnisotropicMetricTensor()
{
  for (char** s : { &this->TensorArray, &this->DirectionArray, &this->SizeArray,
         &this->AspectRatioArray, &this->OutputArrayName, &this->EllipseArrayName })
  {
    delete[] * s;
    *s = nullptr;
  }
}

aqm::MetricOptions vtkAnisotropicMetricTensor::GetMetricOptions() const
{
  return aqm::MakeMetricOptions(this->MetricMode, this->TensorArray, this->DirectionArray,
    this->SizeArray, this->AspectRatioArray, this->UniformSize, this->UniformAspectRatio,
    this->UniformAngle, this->SizeScale);
}

int vtkAnisotropicMetricTensor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  try
  {
    const std::string name = aqm::FromProperty(this->OutputArrayName);
    if (name.empty())
    {
      throw aqm::InputError("the output array needs a name");
    }
    const std::vector<aqm::Metric> metrics = aqm::ReadPointMetrics(input, this->GetMetricOptions());

    output->ShallowCopy(input);
    aqm::AddMetricArrays(output, metrics, name, aqm::FromProperty(this->EllipseArrayName));
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkAnisotropicMetricTensor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  aqm::PrintMetricOptions(os, indent, this->GetMetricOptions());
  os << indent << "OutputArrayName: " << aqm::FromProperty(this->OutputArrayName) << "\n";
  os << indent << "EllipseArrayName: " << aqm::FromProperty(this->EllipseArrayName) << "\n";
}
