// The polish after the global alignment solve (aqm::PolishAlignment).
//
// Each case (seed 1) is taken straight out of the global solve: the mesher with the polish, the
// alignment repair and the rotations off. On fig11 and the thin band, whose 90th percentiles are
// past 10 degrees there, the polish runs and is kept, and then the 90th percentile and the share
// of edges more than 10 degrees off are lower, the median within max(2, its value before) degrees,
// the worst metric scaled Jacobian within 0.01 of its value before or at least 0.5, the mesh
// valid and every boundary node where it was. On holes its median would pass 2 degrees: it runs,
// is not kept, and every node stays where it was. On the boundary layer (90th percentile 0) it
// does not run. With the polish on, the mesher's report says whether it ran and was kept.
#include "Core/aqmAlignmentSolve.h"
#include "Core/aqmMeshCheck.h"
#include "Core/aqmMeshQuality.h"
#include "Core/aqmQuadMesher.h"
#include "aqmBundledCases.h"
#include "aqmMeshTest.h"
#include "aqmTest.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

using namespace aqm;

namespace
{
enum class Expect
{
  Kept,
  Rejected,
  NotRun
};

void Case(const char* dir, const char* file, int mode, Expect expect)
{
  const Problem pb = aqmcases::Read(dir, file, mode);
  QuadMesherSettings settings;
  settings.RepairAlignment = settings.RotatePoorQuads = false;
  settings.Alignment.Global.Polish = false;
  const QuadMesh off = MeshQuads(*pb.Dom, *pb.Field, settings);
  AQM_CHECK(off.GlobalAlignment.PolishRound == 0 && !off.GlobalAlignment.PolishKept,
    file << ": with the polish off, the report says none ran");
  const MixedMesh& before = off.Mesh;
  MixedMesh after = before;
  const auto metric = [&pb](Vec2 p) { return pb.Field->At(p); };
  // The nodes the solve may move: those not on the boundary.
  std::vector<char> movable = aqmtest::BoundaryNodes(before);
  for (char& m : movable)
  {
    m = !m;
  }
  GlobalAlignmentReport report;
  const bool kept = PolishAlignment(after, metric, movable, GlobalAlignmentOptions{}, &report);
  const MeshQuality qb = ComputeMeshQuality(before, *pb.Field);
  const MeshQuality qa = ComputeMeshQuality(after, *pb.Field);
  std::cout << file << ": alignment " << qb.AlignmentMedian << " / " << qb.AlignmentP90 << " ("
            << qb.EdgesOff10Degrees << " off) before, " << qa.AlignmentMedian << " / "
            << qa.AlignmentP90 << " (" << qa.EdgesOff10Degrees << " off) after; metric SJ min "
            << qb.MetricJacobianMin << " -> " << qa.MetricJacobianMin << "; polish round "
            << report.PolishRound << (kept ? ", kept\n" : ", not kept\n");
  AQM_CHECK(kept == report.PolishKept, file << ": the report says what the polish returned");
  const bool ran = report.PolishRound > 0;
  AQM_CHECK((expect == Expect::NotRun) == (qb.AlignmentP90 <= 10.0),
    file << ": the case's 90th percentile before is " << qb.AlignmentP90);
  AQM_CHECK(ran == (expect != Expect::NotRun),
    file << ": the polish ran (round " << report.PolishRound << ")");
  AQM_CHECK(kept == (expect == Expect::Kept), file << ": the polish kept");
  bool same = true;
  bool boundaryStays = true;
  for (size_t v = 0; v < before.Points.size(); ++v)
  {
    const bool moved =
      after.Points[v].x != before.Points[v].x || after.Points[v].y != before.Points[v].y;
    same = same && !moved;
    boundaryStays = boundaryStays && (movable[v] || !moved);
  }
  AQM_CHECK(boundaryStays, file << ": every boundary node where it was");
  AQM_CHECK(kept != same, file << ": the nodes moved if and only if the polish was kept");
  if (kept)
  {
    AQM_CHECK(qa.AlignmentP90 < qb.AlignmentP90, file << ": the 90th percentile falls");
    AQM_CHECK(qa.EdgesOff10Degrees < qb.EdgesOff10Degrees,
      file << ": fewer edges more than 10 degrees off");
    AQM_CHECK(qa.AlignmentMedian <= std::max(2.0, qb.AlignmentMedian) + 1e-12,
      file << ": the median within 2 degrees or its value before");
    AQM_CHECK(qa.MetricJacobianMin >= std::min(qb.MetricJacobianMin - 0.01, 0.5) - 1e-12,
      file << ": the worst quad within 0.01 of its value before or at least 0.5");
  }
  const MeshValidity v = CheckMesh(after, pb.Dom.get(), 30.0);
  AQM_CHECK(v.Valid(), file << ": " << v.Describe());

  // The mesher's own report, with the polish on (and the rest as above).
  settings.Alignment.Global.Polish = true;
  const QuadMesh result = MeshQuads(*pb.Dom, *pb.Field, settings);
  const std::string said = result.GlobalAlignment.ToJson();
  AQM_CHECK(result.GlobalAlignment.PolishKept == kept &&
      (result.GlobalAlignment.PolishRound > 0) == ran &&
      said.find(kept ? "\"PolishKept\": true" : "\"PolishKept\": false") != std::string::npos,
    file << ": the mesher's report " << said);
  double worst = 0.0;
  for (size_t i = 0; i < after.Points.size() && i < result.Mesh.Points.size(); ++i)
  {
    worst = std::max(worst,
      std::max(std::fabs(after.Points[i].x - result.Mesh.Points[i].x),
        std::fabs(after.Points[i].y - result.Mesh.Points[i].y)));
  }
  AQM_CHECK(result.Mesh.Points.size() == after.Points.size() && worst == 0.0,
    file << ": the mesher's mesh is the polished one (" << worst << ")");
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestAlignmentPolish DATA_DIR\n";
    return 2;
  }
  Case(argv[1], "fig11_domain.vtp", 2, Expect::Kept);
  Case(argv[1], "shock_band.vtp", 2, Expect::Kept);
  Case(argv[1], "holes_reentrant.vtp", 2, Expect::Rejected);
  Case(argv[1], "boundary_layer.vtp", 1, Expect::NotRun);
  return aqmtest::Finish("TestAlignmentPolish");
}
