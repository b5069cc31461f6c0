#include "vtkQuadMeshQuality.h"

#include "Core/aqmMeshCheck.h"
#include "Core/aqmMeshQuality.h"
#include "aqmVTKInput.h"

#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkQuadMeshQuality);

namespace aqm
{
void AddQualityArrays(vtkDataSet* output, MeshQuality&& q)
{
  // Each vector is released once copied: at most one array is held twice.
  auto add = [&](const char* name, std::vector<double>& v)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
    std::copy(v.begin(), v.end(), a->GetPointer(0));
    output->GetCellData()->AddArray(a);
    std::vector<double>().swap(v);
  };
  add("MetricScaledJacobian", q.CellMetricJacobian);
  add("PhysicalScaledJacobian", q.CellPhysicalJacobian);
  add("EdgeLengthRatio", q.CellEdgeRatio);
  add("Alignment", q.CellAlignment);
  AddFieldString(output, "MeshQuality", q.ToJson());
}
}

vtkQuadMeshQuality::vtkQuadMeshQuality()
{
  this->SetTensorArray("Metric");
}

vtkQuadMeshQuality::~vtkQuadMeshQuality()
{
  this->SetTensorArray(nullptr);
}

int vtkQuadMeshQuality::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetFieldData()->PassData(input->GetFieldData());
  try
  {
    vtkDataArray* tensors =
      input->GetPointData()->GetArray(this->TensorArray ? this->TensorArray : "");
    if (!tensors ||
      (tensors->GetNumberOfComponents() != 9 && tensors->GetNumberOfComponents() != 6))
    {
      throw std::runtime_error(std::string("no point tensor array (9 or 6 components) named '") +
        (this->TensorArray ? this->TensorArray : "") + "'");
    }
    aqm::MixedMesh mesh;
    std::vector<aqm::Metric> metrics;
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      double x[3], t[9];
      input->GetPoint(i, x);
      mesh.Points.push_back({ x[0], x[1] });
      tensors->GetTuple(i, t);
      const aqm::Metric m = tensors->GetNumberOfComponents() == 9 ? aqm::Metric{ t[0], t[1], t[4] }
                                                                  : aqm::Metric{ t[0], t[3], t[1] };
      if (!m.IsSPD())
      {
        throw std::runtime_error(
          "the tensor at point " + std::to_string(i) + " is not positive definite");
      }
      metrics.push_back(m);
    }
    double signedArea = 0.0;
    std::vector<std::vector<int>> cells;
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      vtkCell* cell = input->GetCell(c);
      const int type = cell->GetCellType();
      const bool second = type == VTK_QUADRATIC_QUAD || type == VTK_BIQUADRATIC_QUAD;
      if (type != VTK_QUAD && type != VTK_TRIANGLE && !second)
      {
        throw std::runtime_error("cell " + std::to_string(c) + " is neither a quad nor a triangle");
      }
      // A second-order quad is measured by its corners' quad.
      std::vector<int> ids;
      for (vtkIdType k = 0; k < (second ? 4 : cell->GetNumberOfPoints()); ++k)
      {
        ids.push_back(static_cast<int>(cell->GetPointId(k)));
      }
      for (size_t k = 0; k < ids.size(); ++k)
      {
        signedArea += aqm::Cross(mesh.Points[ids[k]], mesh.Points[ids[(k + 1) % ids.size()]]);
      }
      cells.push_back(ids);
    }
    // A mesh oriented clockwise as a whole is measured as its mirror orientation.
    const bool reverse = signedArea < 0.0;
    for (auto& ids : cells)
    {
      if (reverse)
      {
        std::reverse(ids.begin(), ids.end());
      }
      if (ids.size() == 4)
      {
        mesh.Quads.push_back({ { ids[0], ids[1], ids[2], ids[3] } });
      }
      else
      {
        mesh.Triangles.push_back({ { ids[0], ids[1], ids[2] } });
      }
    }
    // Cell arrays follow the core's order (quads, then triangles): map back to the input's order.
    aqm::MeshQuality q = aqm::ComputeMeshQuality(mesh, metrics);
    std::vector<double>* arrays[4] = { &q.CellMetricJacobian, &q.CellPhysicalJacobian,
      &q.CellEdgeRatio, &q.CellAlignment };
    for (auto* a : arrays)
    {
      std::vector<double> inOrder(a->size());
      size_t qi = 0, ti = mesh.Quads.size();
      for (size_t c = 0; c < cells.size(); ++c)
      {
        inOrder[c] = (*a)[cells[c].size() == 4 ? qi++ : ti++];
      }
      *a = inOrder;
    }
    aqm::AddQualityArrays(output, std::move(q));
    aqm::AddFieldString(output, "MeshValidity", aqm::CheckMesh(mesh, nullptr, 0.0).Describe());
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkQuadMeshQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TensorArray: " << (this->TensorArray ? this->TensorArray : "") << "\n";
}
