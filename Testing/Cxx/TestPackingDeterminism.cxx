// The same input and seed give identical nodes for any thread count (and a different seed may not);
// and the whole mesher (packing, merge, split, the colour-parallel smoothing, with and without the
// optional augmenting paths and alignment sweeps, the global solve on a window) gives the identical
// mesh for 1, 2 and 4 threads.
// Run on the STDThread backend: Debian's ParaView VTK defaults to Sequential, which would hide any
// dependence on the thread count.
#include "Core/aqmMeshCheck.h"
#include "Core/aqmQuadMesher.h"
#include "aqmBundledCases.h"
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

/// The mesh of a case as flat lists: points, then quad corner ids (as doubles).
std::vector<double> Mesh(const aqm::Problem& pb, int threads, int augment, int align, bool& valid,
  int* rotations = nullptr, size_t maxNodes = 30000)
{
  vtkSMPTools::Initialize(threads);
  aqm::QuadMesherSettings settings;
  settings.AugmentDepth = augment;
  settings.Alignment.Sweeps = align;
  settings.Alignment.Global.MaxNodes = maxNodes;
  const aqm::QuadMesh r = aqm::MeshQuads(*pb.Dom, *pb.Field, settings);
  valid = aqm::CheckMesh(r.Mesh, pb.Dom.get(), 30.0).Valid();
  if (rotations)
  {
    *rotations = r.Rotations;
  }
  std::vector<double> out;
  for (const aqm::Vec2& p : r.Mesh.Points)
  {
    out.push_back(p.x);
    out.push_back(p.y);
  }
  for (const auto& q : r.Mesh.Quads)
  {
    out.insert(out.end(), q.begin(), q.end());
  }
  return out;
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
  for (const char* name : { "fig11_domain.vtp", "shock_band.vtp" })
  {
    const aqm::Problem pb = aqmcases::Read(argv[1], name, 2);
    for (const auto& [augment, align] : { std::pair<int, int>{ 0, 0 }, { 3, 10 } })
    {
      bool v1 = false, v2 = false, v4 = false;
      const std::vector<double> one = Mesh(pb, 1, augment, align, v1);
      const std::vector<double> two = Mesh(pb, 2, augment, align, v2);
      const std::vector<double> four = Mesh(pb, 4, augment, align, v4);
      AQM_CHECK(v1 && v2 && v4,
        name << " (augment " << augment << ", align " << align << "): valid meshes");
      AQM_CHECK(one == two && one == four,
        name << " (augment " << augment << ", align " << align
             << "): the same mesh for 1, 2 and 4 threads");
    }
  }
  // The global solve on a window (fig11 with its limit at 300 of its 1,700 free nodes; its
  // angles measured in parallel).
  {
    const aqm::Problem pb = aqmcases::Read(argv[1], "fig11_domain.vtp", 2);
    bool v1 = false, v2 = false, v4 = false;
    const std::vector<double> one = Mesh(pb, 1, 6, 5, v1, nullptr, 300);
    const std::vector<double> two = Mesh(pb, 2, 6, 5, v2, nullptr, 300);
    const std::vector<double> four = Mesh(pb, 4, 6, 5, v4, nullptr, 300);
    AQM_CHECK(v1 && v2 && v4 && one == two && one == four,
      "fig11_domain.vtp (the global solve on a window of 300 nodes): the same valid mesh for 1, 2 "
      "and 4 threads");
  }
  // The edge rotations at poor quads (RotatePoorQuads) where they apply: a random input of
  // TestRandomInputs (seed 190) with one.
  {
    const aqm::Problem pb = aqmcases::Read(argv[1], "wavy_annulus_turning.vtp", 1);
    bool v1 = false, v2 = false, v4 = false;
    int r1 = 0, r2 = 0, r4 = 0;
    const std::vector<double> one = Mesh(pb, 1, 6, 5, v1, &r1);
    const std::vector<double> two = Mesh(pb, 2, 6, 5, v2, &r2);
    const std::vector<double> four = Mesh(pb, 4, 6, 5, v4, &r4);
    AQM_CHECK(v1 && v2 && v4 && r1 > 0 && r1 == r2 && r1 == r4,
      "wavy_annulus_turning: valid meshes with rotations (" << r1 << ", " << r2 << ", " << r4
                                                            << ")");
    AQM_CHECK(
      one == two && one == four, "wavy_annulus_turning: the same mesh for 1, 2 and 4 threads");
  }
  return aqmtest::Finish("TestPackingDeterminism");
}
