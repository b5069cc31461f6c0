// vtkAnisotropicQuadMesher on the bundled cases, in its three output modes: every output passes the
// validity check (the filter enforces it: an invalid mesh would be an error and an empty output),
// the all-quad mode gives only VTK_QUAD cells, and the counts relate as the templates say.
//
// Usage: TestQuadMesher DATA_DIR
#include "Core/aqmMeshCheck.h"
#include "Core/aqmQuadMesher.h"
#include "aqmBundledCases.h"
#include "aqmTest.h"
#include "vtkAnisotropicQuadMesher.h"

#include "vtkCellType.h"

#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"
#include <cmath>

namespace
{
struct Counts
{
  vtkIdType Quads = 0, Triangles = 0, Points = 0;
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

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    return 2;
  }
  for (const auto& k : aqmcases::Cases)
  {
    auto input = aqmtest::ReadCase(argv[1], k.File);
    const Counts tri = Run(input, k.Mode, vtkAnisotropicQuadMesher::TRIANGLES, k.File);
    const Counts dom = Run(input, k.Mode, vtkAnisotropicQuadMesher::QUAD_DOMINANT, k.File);
    const Counts all = Run(input, k.Mode, vtkAnisotropicQuadMesher::ALL_QUAD, k.File);
    AQM_CHECK(
      tri.Quads == 0 && tri.Triangles > 0, k.File << ": the triangulation has only triangles");
    AQM_CHECK(
      2 * dom.Quads + dom.Triangles == tri.Triangles, k.File << ": each quad merges two triangles");
    AQM_CHECK(dom.Quads > dom.Triangles, k.File << ": most triangles are merged");
    AQM_CHECK(all.Triangles == 0, k.File << ": all-quad has no triangle");
    AQM_CHECK(all.Quads == 4 * dom.Quads + 3 * dom.Triangles, k.File << ": the templates' counts");
  }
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
  return aqmtest::Finish("TestQuadMesher");
}
