// The quality measures on meshes whose answers are known: a structured grid matching its metric,
// the same grid against a rotated metric, a distorted mesh, and bad input to the filter.
#include "aqmTest.h"
#include "vtkQuadMeshQuality.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <functional>

namespace
{
/// An n x n grid of quads of size hx x hy, rotated by `angle`, with a metric per point.
vtkSmartPointer<vtkUnstructuredGrid> Grid(int n, double hx, double hy, double angle,
  const std::function<void(double*)>& tensor, bool clockwise = false)
{
  auto g = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> m;
  m->SetName("Metric");
  m->SetNumberOfComponents(9);
  const double c = std::cos(angle), s = std::sin(angle);
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double x = i * hx, y = j * hy;
      p->InsertNextPoint(c * x - s * y, s * x + c * y, 0.0);
      double t[9];
      tensor(t);
      m->InsertNextTuple(t);
    }
  }
  g->SetPoints(p);
  g->GetPointData()->AddArray(m);
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      vtkIdType q[4] = { j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1,
        (j + 1) * (n + 1) + i };
      if (clockwise)
      {
        std::swap(q[1], q[3]);
      }
      g->InsertNextCell(VTK_QUAD, 4, q);
    }
  }
  return g;
}

void Tensor(double* t, double hx, double hy, double angle)
{
  const double c = std::cos(angle), s = std::sin(angle);
  const double a = 1.0 / (hx * hx), b = 1.0 / (hy * hy);
  const double m[9] = { a * c * c + b * s * s, (a - b) * c * s, 0, (a - b) * c * s,
    a * s * s + b * c * c, 0, 0, 0, 1 };
  std::copy(m, m + 9, t);
}

double Field(vtkDataSet* d, const std::string& key)
{
  auto* a = vtkStringArray::SafeDownCast(d->GetFieldData()->GetAbstractArray("MeshQuality"));
  if (!a)
  {
    return NAN;
  }
  const std::string s = a->GetValue(0);
  const size_t k = s.find("\"" + key + "\": ");
  return k == std::string::npos ? NAN : std::atof(s.c_str() + k + key.size() + 4);
}

vtkSmartPointer<vtkDataSet> Measure(vtkDataSet* in, int* errorsOut = nullptr)
{
  vtkNew<vtkQuadMeshQuality> q;
  aqmtest::ErrorCapture errors(q);
  q->SetInputData(in);
  q->Update();
  if (errorsOut)
  {
    *errorsOut = errors.Count;
  }
  return q->GetOutput();
}
}

int main()
{
  const double a = 0.3;
  // Rectangles 4 x 1 at 0.3 rad, metric asking for exactly that: perfect.
  auto perfect = Grid(10, 4.0, 1.0, a, [&](double* t) { Tensor(t, 4.0, 1.0, a); });
  auto out = Measure(perfect);
  AQM_CHECK(
    std::fabs(Field(out, "EdgesInBand") - 1.0) < 1e-12, "perfect grid: every edge in the band");
  AQM_CHECK(
    std::fabs(Field(out, "EdgeLengthMedian") - 1.0) < 1e-9, "perfect grid: metric length 1");
  AQM_CHECK(std::fabs(Field(out, "MetricJacobianMin") - 1.0) < 1e-9,
    "perfect grid: metric scaled Jacobian 1");
  AQM_CHECK(
    Field(out, "AlignmentP90") < 1e-6, "perfect grid: aligned, got " << Field(out, "AlignmentP90"));
  AQM_CHECK(std::fabs(Field(out, "ElementsOverMetricArea") - 1.0) < 1e-9,
    "perfect grid: one element per unit metric area");
  AQM_CHECK(Field(out, "IrregularVertices") == 0.0, "perfect grid: no irregular vertex");
  AQM_CHECK(out->GetCellData()->GetArray("MetricScaledJacobian") != nullptr, "cell array");
  // The same grid against a metric rotated by 30 degrees more and twice as fine across.
  auto rotated = Grid(10, 4.0, 1.0, a, [&](double* t) { Tensor(t, 4.0, 0.5, a + M_PI / 6); });
  out = Measure(rotated);
  AQM_CHECK(
    std::fabs(Field(out, "AlignmentMedian") - 30.0) < 1e-6, "rotated metric: 30 degrees off");
  // Every edge off; of the 220 edges of the 10 x 10 grid, the 40 on its boundary.
  AQM_CHECK(Field(out, "EdgesOff10Degrees") == 1.0 &&
      std::fabs(Field(out, "BoundaryEdgesOff10Degrees") - 40.0 / 220.0) < 1e-5,
    "rotated metric: every edge off, the boundary's 40 of 220, got "
      << Field(out, "EdgesOff10Degrees") << ", " << Field(out, "BoundaryEdgesOff10Degrees"));
  AQM_CHECK(Field(out, "MetricJacobianMean") < 0.9, "rotated metric: metric shape degraded");
  AQM_CHECK(std::fabs(Field(out, "PhysicalJacobianMean") - 1.0) < 1e-9,
    "rotated metric: physical shape still perfect");
  // An isotropic metric has no axes: a grid at 30 degrees to the x axis, which the decomposition
  // of an exact multiple of the identity returns, is not 30 degrees off (its edges are left out of
  // the alignment); a metric only just anisotropic (sizes 1e-4 apart) still measures them.
  out = Measure(Grid(6, 1.0, 1.0, M_PI / 6, [&](double* t) { Tensor(t, 1.0, 1.0, 0.0); }));
  AQM_CHECK(Field(out, "IsotropicEdges") == 1.0 && Field(out, "AlignmentP90") == 0.0,
    "isotropic metric: no edge aligned or not, got " << Field(out, "IsotropicEdges") << ", "
                                                     << Field(out, "AlignmentP90"));
  AQM_CHECK(std::isnan(out->GetCellData()->GetArray("Alignment")->GetComponent(0, 0)),
    "isotropic metric: a cell's alignment is undefined (NaN)");
  out = Measure(Grid(6, 1.0, 1.0, M_PI / 6, [&](double* t) { Tensor(t, 1.0001, 1.0, 0.0); }));
  AQM_CHECK(
    Field(out, "IsotropicEdges") == 0.0 && std::fabs(Field(out, "AlignmentMedian") - 30.0) < 1e-6,
    "nearly isotropic metric: measured, got " << Field(out, "AlignmentMedian"));
  // Clockwise as a whole: measured as counter-clockwise.
  out = Measure(Grid(
    4, 1.0, 1.0, 0.0, [&](double* t) { Tensor(t, 1.0, 1.0, 0.0); }, true));
  AQM_CHECK(std::fabs(Field(out, "MetricJacobianMin") - 1.0) < 1e-9, "clockwise grid measured");
  // Bad input: no tensors.
  auto bare = Grid(2, 1.0, 1.0, 0.0, [&](double* t) { Tensor(t, 1.0, 1.0, 0.0); });
  bare->GetPointData()->RemoveArray("Metric");
  int errors = 0;
  out = Measure(bare, &errors);
  AQM_CHECK(
    errors > 0 && out->GetNumberOfCells() == 0, "missing tensor array: error, empty output");
  return aqmtest::Finish("TestMeshQuality");
}
