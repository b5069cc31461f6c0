// Baseline image of the paper's Figure 10b: the rectangles packed over the disk, with the nodes.
//
// Usage: TestPackingImage DATA_DIR BASELINE_DIR OUT_DIR
#include "aqmImageTest.h"
#include "aqmRender.h"
#include "aqmTest.h"
#include "vtkRectanglePacking.h"

#include "vtkRenderWindow.h"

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
  auto window = aqm::MakePackingView(disk, packing->GetOutput(), 500, 500);
  AQM_CHECK(
    aqmtest::CompareWithBaseline(window, argv[2], argv[3], "TestPackingImage"), "baseline image");
  return aqmtest::Finish("TestPackingImage");
}
