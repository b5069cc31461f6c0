#include "vtkHessianMetric.h"

#include "Core/aqmError.h"
#include "Core/aqmHessianMetric.h"
#include "aqmVTKInput.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// The names, comma-separated.
std::string Joined(const std::vector<std::string>& names)
{
  std::string all;
  for (const std::string& n : names)
  {
    all += (all.empty() ? "" : ",") + n;
  }
  return all;
}
}

vtkStandardNewMacro(vtkHessianMetric);

vtkHessianMetric::vtkHessianMetric()
{
  this->SetOutputArrayName("Metric");
  this->SetEllipseArrayName("MetricEllipse");
  this->SetHessianArrayName("Hessian");
}

vtkHessianMetric::~vtkHessianMetric()
{
  for (char** s : { &this->SolutionArray, &this->OutputArrayName, &this->EllipseArrayName,
         &this->HessianArrayName })
  {
    delete[] * s;
    *s = nullptr;
  }
}

int vtkHessianMetric::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  this->SetProgressText("Reading the solution");
  this->UpdateProgress(0.0);
  try
  {
    const std::string name = aqm::FromProperty(this->OutputArrayName);
    if (name.empty())
    {
      throw aqm::InputError("the output array needs a name");
    }
    std::vector<std::string> names;
    for (const std::string& a : this->SolutionArrays)
    {
      if (std::find(names.begin(), names.end(), a) == names.end())
      {
        names.push_back(a);
      }
    }
    const std::string first = aqm::FromProperty(this->SolutionArray);
    if (!first.empty())
    {
      names.erase(std::remove(names.begin(), names.end(), first), names.end());
      names.insert(names.begin(), first); // SolutionArray first, as documented
    }
    vtkDataArray* active = input ? input->GetPointData()->GetScalars() : nullptr;
    if (names.empty() && active && active->GetName() && *active->GetName())
    {
      names.emplace_back(active->GetName()); // none named: the active point scalars
    }
    if (names.empty())
    {
      throw aqm::InputError("no solution array named, and the input has no active point scalars");
    }
    const aqm::SampledField field = aqm::ToSampledField(input, names);
    aqm::HessianMetricOptions options;
    options.TargetElements = this->TargetElements;
    options.Norm = this->ErrorNorm;
    options.MinSize = this->MinimumSize;
    options.MaxSize = this->MaximumSize;
    options.MaxAspectRatio = this->MaximumAspectRatio;
    options.Gradation = this->Gradation;
    // Progress between the stages, and abort (an empty output, no error).
    options.Progress = aqm::StageProgress(this);
    aqm::HessianMetricReport report;
    std::vector<aqm::Metric> hessian;
    const std::vector<aqm::Metric> metrics = aqm::HessianMetric(field, options, report, &hessian);

    output->ShallowCopy(input);
    aqm::AddMetricArrays(output, metrics, name, aqm::FromProperty(this->EllipseArrayName));
    const std::string hessianName = aqm::FromProperty(this->HessianArrayName);
    if (!hessianName.empty())
    {
      vtkNew<vtkDoubleArray> h;
      h->SetName(hessianName.c_str());
      h->SetNumberOfComponents(9);
      h->SetNumberOfTuples(static_cast<vtkIdType>(hessian.size()));
      for (size_t i = 0; i < hessian.size(); ++i)
      {
        const aqm::Metric& m = hessian[i];
        const double t[9] = { m.xx, m.xy, 0.0, m.xy, m.yy, 0.0, 0.0, 0.0, 0.0 };
        h->SetTypedTuple(static_cast<vtkIdType>(i), t);
      }
      output->GetPointData()->AddArray(h);
    }
    std::ostringstream json;
    json << "{\"TargetElements\": " << this->TargetElements
         << ", \"Complexity\": " << report.Complexity << ", \"ErrorNorm\": " << this->ErrorNorm
         << ", \"MinimumSize\": " << report.MinSize << ", \"MaximumSize\": " << report.MaxSize
         << ", \"MaximumAspectRatio\": " << this->MaximumAspectRatio
         << ", \"Gradation\": " << this->Gradation
         << ", \"ClampedMinimumSize\": " << report.ClampedMinSize
         << ", \"ClampedMaximumSize\": " << report.ClampedMaxSize
         << ", \"ClampedAspectRatio\": " << report.ClampedAspect
         << ", \"GradedPoints\": " << report.GradedPoints
         << ", \"GradationSteps\": " << report.GradationSteps
         << ", \"WideFits\": " << report.WideFits << ", \"UnusedPoints\": " << report.UnusedPoints
         << ", \"Fields\": " << report.Fields << ", \"ConstantFields\": " << report.ConstantFields
         << ", \"LinearFields\": " << report.LinearFields
         << ", \"ZeroHessian\": " << (report.ZeroHessian ? "true" : "false")
         << ", \"TargetReached\": " << (report.TargetReached ? "true" : "false")
         << ", \"SearchConverged\": " << (report.SearchConverged ? "true" : "false")
         << ", \"RecoverySeconds\": " << report.RecoverySeconds
         << ", \"MetricSeconds\": " << report.MetricSeconds << "}";
    aqm::AddFieldString(output, "HessianMetric", json.str());
    if (report.ZeroHessian)
    {
      vtkWarningMacro(<< "the Hessian of " << (report.Fields > 1 ? "every field of '" : "'")
                      << Joined(names)
                      << "' vanishes (linear or constant fields): the metric is uniform");
    }
    else if (report.LinearFields > 0)
    {
      vtkWarningMacro(<< report.LinearFields << " of the " << report.Fields << " fields of '"
                      << Joined(names) << "' " << (report.LinearFields == 1 ? "is" : "are")
                      << " linear (the Hessian vanishes) and left out");
    }
    if (!report.SearchConverged)
    {
      vtkWarningMacro(<< "the search for the metric's scale stopped at " << report.Complexity
                      << " elements for the " << this->TargetElements << " asked");
    }
    else if (!report.TargetReached)
    {
      const double asked = this->TargetElements, got = report.Complexity;
      if (got > asked)
      {
        vtkWarningMacro(<< "the size bounds [" << report.MinSize << ", " << report.MaxSize
                        << "] force at least " << got << " elements, more than the " << asked
                        << " asked");
      }
      else
      {
        vtkWarningMacro(<< "the size bounds [" << report.MinSize << ", " << report.MaxSize
                        << "] allow at most " << got << " elements, fewer than the " << asked
                        << " asked");
      }
    }
  }
  catch (const aqm::Aborted&)
  {
    output->Initialize();
    this->SetProgressText(nullptr);
    return 1;
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    this->SetProgressText(nullptr);
    vtkErrorMacro(<< e.what());
    return 0;
  }
  // No stage's name left for the next run's first progress event.
  this->SetProgressText(nullptr);
  return 1;
}

void vtkHessianMetric::AddSolutionArray(const char* name)
{
  if (name && *name)
  {
    this->SolutionArrays.emplace_back(name);
    this->Modified();
  }
}

void vtkHessianMetric::ClearSolutionArrays()
{
  if (!this->SolutionArrays.empty())
  {
    this->SolutionArrays.clear();
    this->Modified();
  }
}

int vtkHessianMetric::GetNumberOfSolutionArrays() const
{
  return static_cast<int>(this->SolutionArrays.size());
}

const char* vtkHessianMetric::GetSolutionArrayName(int i) const
{
  return i >= 0 && i < this->GetNumberOfSolutionArrays() ? this->SolutionArrays[i].c_str()
                                                         : nullptr;
}

void vtkHessianMetric::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SolutionArray: " << aqm::FromProperty(this->SolutionArray) << "\n";
  os << indent << "SolutionArrays: " << Joined(this->SolutionArrays) << "\n";
  os << indent << "TargetElements: " << this->TargetElements << "\n";
  os << indent << "ErrorNorm: " << this->ErrorNorm << "\n";
  os << indent << "MinimumSize: " << this->MinimumSize << "\n";
  os << indent << "MaximumSize: " << this->MaximumSize << "\n";
  os << indent << "MaximumAspectRatio: " << this->MaximumAspectRatio << "\n";
  os << indent << "Gradation: " << this->Gradation << "\n";
  os << indent << "OutputArrayName: " << aqm::FromProperty(this->OutputArrayName) << "\n";
  os << indent << "EllipseArrayName: " << aqm::FromProperty(this->EllipseArrayName) << "\n";
  os << indent << "HessianArrayName: " << aqm::FromProperty(this->HessianArrayName) << "\n";
}
