// vtkAnisotropicMetricTensor, the helper that builds the 9-component metric array:
//  - from direction/size/aspect arrays it reproduces the bundled cases' own "Metric" arrays (made
//    independently by Data/make_cases.py) to 1e-9, and its ellipse tensor E satisfies E M E = I;
//  - the mesher in TENSOR mode on its output gives a valid mesh, the same as the mesher reading
//    the direction/size/aspect arrays itself;
//  - it works on any dataset (an image), and bad arrays give an error and an empty output.
#include "aqmTest.h"
#include "vtkAnisotropicMetricTensor.h"
#include "vtkAnisotropicQuadMesher.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>

namespace
{
/// Largest relative difference of the in-plane blocks of two 9-component arrays.
double BlockDifference(vtkDataArray* a, vtkDataArray* b)
{
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    double s[9], t[9];
    a->GetTuple(i, s);
    b->GetTuple(i, t);
    const double scale = std::fabs(t[0]) + std::fabs(t[4]);
    for (int k : { 0, 1, 3, 4 })
    {
      worst = std::max(worst, std::fabs(s[k] - t[k]) / scale);
    }
  }
  return worst;
}

/// Largest deviation of E M E from the identity (in-plane blocks).
double EllipseDeviation(vtkDataArray* metric, vtkDataArray* ellipse)
{
  double worst = 0.0;
  for (vtkIdType i = 0; i < metric->GetNumberOfTuples(); ++i)
  {
    double m[9], e[9];
    metric->GetTuple(i, m);
    ellipse->GetTuple(i, e);
    // ME = M E, then E (M E), 2x2 blocks (row-major, indices 0 1 / 3 4).
    const double me00 = m[0] * e[0] + m[1] * e[3], me01 = m[0] * e[1] + m[1] * e[4];
    const double me10 = m[3] * e[0] + m[4] * e[3], me11 = m[3] * e[1] + m[4] * e[4];
    const double r00 = e[0] * me00 + e[1] * me10, r01 = e[0] * me01 + e[1] * me11;
    const double r11 = e[3] * me01 + e[4] * me11;
    worst = std::max({ worst, std::fabs(r00 - 1.0), std::fabs(r01), std::fabs(r11 - 1.0) });
  }
  return worst;
}

vtkIdType MeshQuads(vtkAnisotropicQuadMesher* mesher, std::string& validity)
{
  mesher->Update();
  vtkUnstructuredGrid* out = mesher->GetOutput();
  auto* v = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("MeshValidity"));
  validity = v ? v->GetValue(0) : std::string("(no MeshValidity)");
  return out->GetNumberOfCells();
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestMetricTensor DATA_DIR\n";
    return 2;
  }
  const std::string data = argv[1];

  for (const char* file : { "fig10_disk.vtp", "holes_reentrant.vtp" })
  {
    vtkSmartPointer<vtkPolyData> pd = aqmtest::ReadCase(data, file);
    vtkNew<vtkAnisotropicMetricTensor> helper;
    helper->SetInputData(pd);
    helper->SetOutputArrayName("Built");
    helper->SetMetricMode(vtkAnisotropicMetricTensor::DIRECTION_SIZE_ASPECT);
    helper->SetDirectionArray("X2");
    helper->SetSizeArray("BaseSize");
    helper->SetAspectRatioArray("AspectRatio");
    helper->Update();
    vtkDataSet* out = helper->GetOutput();
    vtkDataArray* built = out->GetPointData()->GetArray("Built");
    vtkDataArray* ellipse = out->GetPointData()->GetArray("MetricEllipse");
    AQM_CHECK(built && built->GetNumberOfComponents() == 9 &&
        built->GetNumberOfTuples() == pd->GetNumberOfPoints(),
      file << ": a 9-component tensor per point");
    AQM_CHECK(ellipse && ellipse->GetNumberOfComponents() == 9, file << ": the ellipse tensor");
    AQM_CHECK(out->GetPointData()->GetTensors() == built, file << ": the tensor is active");
    AQM_CHECK(out->GetNumberOfCells() == pd->GetNumberOfCells(), file << ": the input passes");
    if (!built || !ellipse)
    {
      continue;
    }
    const double diff = BlockDifference(built, pd->GetPointData()->GetArray("Metric"));
    const double dev = EllipseDeviation(built, ellipse);
    std::cout << file << ": relative difference to the case's Metric " << diff << ", |E M E - I| "
              << dev << "\n";
    AQM_CHECK(diff < 1e-9, file << ": the same tensor as make_cases.py, difference " << diff);
    AQM_CHECK(dev < 1e-9, file << ": the ellipse is M^(-1/2), deviation " << dev);

    // The mesher reading the helper's tensor, against the mesher reading the arrays itself.
    vtkNew<vtkAnisotropicQuadMesher> byTensor, byArrays;
    byTensor->SetInputConnection(helper->GetOutputPort());
    byTensor->SetMetricMode(vtkAnisotropicQuadMesher::TENSOR);
    byTensor->SetTensorArray("Built");
    byArrays->SetInputData(pd);
    byArrays->SetMetricMode(vtkAnisotropicQuadMesher::DIRECTION_SIZE_ASPECT);
    byArrays->SetDirectionArray("X2");
    byArrays->SetSizeArray("BaseSize");
    byArrays->SetAspectRatioArray("AspectRatio");
    std::string v1, v2;
    const vtkIdType n1 = MeshQuads(byTensor, v1), n2 = MeshQuads(byArrays, v2);
    std::cout << file << ": " << n1 << " quads through the helper, " << n2 << " directly; " << v1
              << "\n";
    AQM_CHECK(n1 > 100, file << ": a mesh through the helper");
    AQM_CHECK(aqmtest::IsValidMesh(v1), file << ": valid mesh, got " << v1);
    // Log-Euclidean interpolation of the same tensors: the same mesh up to rounding.
    AQM_CHECK(std::abs(n1 - n2) <= n2 / 50, file << ": " << n1 << " vs " << n2 << " quads");
  }

  // Any dataset, UNIFORM mode with the automatic size: an image of 5 x 4 points.
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(5, 4, 1);
    image->SetSpacing(3.0, 4.0, 1.0);
    vtkNew<vtkAnisotropicMetricTensor> helper;
    helper->SetInputData(image);
    helper->SetMetricMode(vtkAnisotropicMetricTensor::UNIFORM);
    helper->SetUniformAspectRatio(4.0);
    helper->SetUniformAngle(90.0);
    helper->Update();
    vtkDataArray* m = helper->GetOutput()->GetPointData()->GetArray("Metric");
    AQM_CHECK(vtkImageData::SafeDownCast(helper->GetOutput()) && m && m->GetNumberOfTuples() == 20,
      "an image in, an image with the tensor out");
    if (m)
    {
      // A 12 x 12 image: short size diagonal/30 along x (the long side is along y), long size 4
      // times that.
      const double h = std::hypot(12.0, 12.0) / 30.0, a = 4.0;
      double t[9];
      m->GetTuple(7, t);
      AQM_CHECK(std::fabs(t[0] - 1.0 / (h * h)) < 1e-9 &&
          std::fabs(t[4] - 1.0 / (a * a * h * h)) < 1e-9 && std::fabs(t[1]) < 1e-9,
        "uniform tensor diag(" << t[0] << ", " << t[4] << ")");
    }
  }

  // Bad input: an error naming what is wrong, and an empty output.
  {
    vtkSmartPointer<vtkPolyData> pd = aqmtest::ReadCase(data, "fig10_disk.vtp");
    vtkNew<vtkDoubleArray> bad;
    bad->SetName("BadAspect");
    bad->SetNumberOfTuples(pd->GetNumberOfPoints());
    bad->Fill(0.5);
    pd->GetPointData()->AddArray(bad);
    struct Case
    {
      const char* Direction;
      const char* Size;
      const char* Aspect;
      const char* Expected;
    };
    for (const Case& c : { Case{ "NoSuchArray", "", "", "no point array named 'NoSuchArray'" },
           Case{ "BaseSize", "", "", "has 1 components; 2 or 3 are needed" },
           Case{ "X2", "X2", "", "components; a scalar is needed" },
           Case{ "X2", "BaseSize", "BadAspect", "aspect ratio at point 0" } })
    {
      vtkNew<vtkAnisotropicMetricTensor> helper;
      aqmtest::ErrorCapture errors(helper);
      helper->SetInputData(pd);
      helper->SetMetricMode(vtkAnisotropicMetricTensor::DIRECTION_SIZE_ASPECT);
      helper->SetDirectionArray(c.Direction);
      helper->SetSizeArray(c.Size);
      helper->SetAspectRatioArray(c.Aspect);
      helper->Update();
      AQM_CHECK(errors.Text.find(c.Expected) != std::string::npos,
        "error for direction " << c.Direction << ": got '" << errors.Text << "'");
      AQM_CHECK(helper->GetOutput()->GetNumberOfPoints() == 0, "empty output after an error");
    }
    vtkNew<vtkAnisotropicMetricTensor> helper;
    aqmtest::ErrorCapture errors(helper);
    helper->SetInputData(pd);
    helper->SetMetricMode(vtkAnisotropicMetricTensor::TENSOR);
    helper->SetTensorArray("X2");
    helper->Update();
    AQM_CHECK(errors.Text.find("has 3 components; 9 (full) or 6") != std::string::npos,
      "tensor with 3 components: '" << errors.Text << "'");
  }
  return aqmtest::Finish("TestMetricTensor");
}
