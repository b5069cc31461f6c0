// The same input and seed give identical nodes for any thread count (and a different seed may not).
#include "aqmTest.h"
#include "vtkRectanglePacking.h"

#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include <vector>

namespace
{
std::vector<double> Pack(vtkPolyData* pd, int threads, int seed)
{
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkRectanglePacking> f;
  f->SetInputData(pd);
  f->SetMetricMode(vtkRectanglePacking::DIRECTION_SIZE_ASPECT);
  f->SetDirectionArray("X2");
  f->SetSizeArray("BaseSize");
  f->SetAspectRatioArray("AspectRatio");
  f->SetSeed(seed);
  f->OutputRectanglesOff();
  f->Update();
  std::vector<double> xy;
  vtkPoints* p = f->GetOutput()->GetPoints();
  for (vtkIdType i = 0; p && i < p->GetNumberOfPoints(); ++i)
  {
    double x[3];
    p->GetPoint(i, x);
    xy.push_back(x[0]);
    xy.push_back(x[1]);
  }
  return xy;
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    return 2;
  }
  vtkSMPTools::SetBackend("STDThread");
  for (const char* name : { "fig10_disk.vtp", "holes_reentrant.vtp" })
  {
    auto pd = aqmtest::ReadCase(argv[1], name);
    const std::vector<double> one = Pack(pd, 1, 1);
    const std::vector<double> two = Pack(pd, 2, 1);
    const std::vector<double> four = Pack(pd, 4, 1);
    const std::vector<double> again = Pack(pd, 2, 1);
    AQM_CHECK(!one.empty(), name << ": nodes packed");
    AQM_CHECK(one == two, name << ": 1 and 2 threads give identical nodes");
    AQM_CHECK(one == four, name << ": 1 and 4 threads give identical nodes");
    AQM_CHECK(two == again, name << ": two runs give identical nodes");
    const std::vector<double> other = Pack(pd, 2, 2);
    AQM_CHECK(other != one, name << ": another seed gives another packing");
  }
  return aqmtest::Finish("TestPackingDeterminism");
}
