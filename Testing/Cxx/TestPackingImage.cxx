// Baseline image of the paper's Figure 10b: the rectangles packed over the disk, with the nodes.
//
// Usage: TestPackingImage DATA_DIR BASELINE_DIR OUT_DIR
#include "aqmImageTest.h"
#include "aqmTest.h"
#include "vtkRectanglePacking.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLookupTable.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr << "usage: TestPackingImage DATA_DIR BASELINE_DIR OUT_DIR\n";
    return 2;
  }
  auto disk = aqmtest::ReadCase(argv[1], "fig10_disk.vtp");
  vtkNew<vtkRectanglePacking> packing;
  packing->SetInputData(disk);
  packing->SetMetricMode(vtkRectanglePacking::DIRECTION_SIZE_ASPECT);
  packing->SetDirectionArray("X2");
  packing->SetSizeArray("BaseSize");
  packing->SetAspectRatioArray("AspectRatio");
  packing->Update();
  AQM_CHECK(packing->GetOutput()->GetNumberOfVerts() > 100, "the disk packs more than 100 nodes");

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  // The domain, light grey.
  vtkNew<vtkPolyDataMapper> domainMapper;
  domainMapper->SetInputData(disk);
  domainMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> domain;
  domain->SetMapper(domainMapper);
  domain->GetProperty()->SetColor(0.85, 0.85, 0.85);
  renderer->AddActor(domain);
  // The rectangles, as outlines, and the nodes, coloured by kind (corner red, boundary green,
  // interior blue); unlit, so that lines keep their colour.
  vtkNew<vtkLookupTable> kinds;
  kinds->SetNumberOfTableValues(3);
  kinds->SetTableValue(0, 0.85, 0.1, 0.1);
  kinds->SetTableValue(1, 0.1, 0.55, 0.1);
  kinds->SetTableValue(2, 0.1, 0.2, 0.8);
  kinds->SetTableRange(0, 2);
  kinds->Build();
  vtkNew<vtkPolyDataMapper> cellsMapper;
  cellsMapper->SetInputConnection(packing->GetOutputPort());
  cellsMapper->SetScalarModeToUsePointFieldData();
  cellsMapper->SelectColorArray("Kind");
  cellsMapper->SetLookupTable(kinds);
  cellsMapper->UseLookupTableScalarRangeOn();
  vtkNew<vtkActor> cells;
  cells->SetMapper(cellsMapper);
  cells->GetProperty()->SetRepresentationToWireframe();
  cells->GetProperty()->SetAmbient(1.0);
  cells->GetProperty()->SetDiffuse(0.0);
  cells->GetProperty()->SetLineWidth(1.5);
  cells->GetProperty()->SetPointSize(4);
  renderer->AddActor(cells);
  domain->GetProperty()->SetAmbient(1.0);
  domain->GetProperty()->SetDiffuse(0.0);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(500, 500);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 0, 300);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(62);
  renderer->ResetCameraClippingRange();
  AQM_CHECK(
    aqmtest::CompareWithBaseline(window, argv[2], argv[3], "TestPackingImage"), "baseline image");
  return aqmtest::Finish("TestPackingImage");
}
