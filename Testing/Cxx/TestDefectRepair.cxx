// The repair of the packed nodes' lattice defects (aqm::RepairLatticeDefects).
//
// 1. A lattice of 2 x 1 cells (the metric's unit cell at packing size) with one node too many:
//    steps 5 and 6 leave triangles and irregular nodes around it. The repair removes every
//    irregular vertex the split would make (counted here on SplitToQuads' mesh, independently of
//    the report, before and after); the area, the boundary edges and the fixed nodes stay, every
//    quad is strictly convex, every edge a side of one or two elements, every node in the mesh;
//    the same input gives the same mesh.
// 2. The lattice alone: nothing to repair, nothing changes. With MaxNodes 0: skipped, unchanged.
// 3. The mesher on fig11, holes and the thin band (seed 1), the repair on and off: valid meshes;
//    fewer irregular vertices with it where the report says it removed some; the alignment's
//    median within 0.75 degrees and its 90th percentile within 1 degree of the mesh without it
//    (without the repair's alignment check the band's went from 9.0 to 13.7 degrees); the filter's
//    property and summary reach the core. The airfoil at x0.5: its worst quad, at the trailing
//    edge, no worse with the repair (patches do not reach sharp corners).
#include "Core/aqmDefectRepair.h"
#include "Core/aqmMeshCheck.h"
#include "Core/aqmMeshQuality.h"
#include "Core/aqmQuadMesher.h"
#include "Core/aqmTriangulation.h"
#include "aqmBundledCases.h"
#include "aqmMeshTest.h"
#include "aqmTest.h"
#include "vtkAnisotropicQuadMesher.h"

#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <set>

using namespace aqm;
using aqmtest::Area;
using aqmtest::Edges;
using aqmtest::StrictlyConvex;

namespace
{
/// Cells of 2 x 1 at packing size (M / 4): M = diag(1, 4).
const auto Lattice = [](Vec2) { return Metric{ 1.0, 0.0, 4.0 }; };

struct Grid
{
  std::vector<Vec2> Points; ///< the boundary's nodes first, in loop order
  std::vector<std::array<int, 2>> Segments;
  int Fixed = 0;
};

/// nx x ny cells of 2 x 1, and optionally one node more inside, at `extra`.
Grid MakeGrid(int nx, int ny, const Vec2* extra)
{
  Grid g;
  auto at = [](int i, int j) { return Vec2{ 2.0 * i, 1.0 * j }; };
  for (int i = 0; i < nx; ++i)
  {
    g.Points.push_back(at(i, 0));
  }
  for (int j = 0; j < ny; ++j)
  {
    g.Points.push_back(at(nx, j));
  }
  for (int i = nx; i > 0; --i)
  {
    g.Points.push_back(at(i, ny));
  }
  for (int j = ny; j > 0; --j)
  {
    g.Points.push_back(at(0, j));
  }
  g.Fixed = static_cast<int>(g.Points.size());
  for (int k = 0; k < g.Fixed; ++k)
  {
    g.Segments.push_back({ { k, (k + 1) % g.Fixed } });
  }
  for (int j = 1; j < ny; ++j)
  {
    for (int i = 1; i < nx; ++i)
    {
      g.Points.push_back(at(i, j));
    }
  }
  if (extra)
  {
    g.Points.push_back(*extra);
  }
  return g;
}

MixedMesh QuadDominant(const Grid& g)
{
  Triangulation t(g.Points, g.Segments);
  t.FlipToMetricDelaunay(Lattice);
  MixedMesh m = MergeTriangles(g.Points, t.Triangles(), Lattice, MergeScore::Metric, 6, 0.1, 0.3);
  RecutLeftoverTriangles(m, Lattice);
  return m;
}

/// Interior vertices of SplitToQuads' mesh with other than four edges.
int SplitIrregular(const MixedMesh& m)
{
  const MixedMesh fine = SplitToQuads(m, {});
  const std::vector<char> boundary = aqmtest::BoundaryNodes(fine);
  std::map<int, int> degree;
  for (const auto& [e, n] : Edges(fine))
  {
    ++degree[e.first];
    ++degree[e.second];
  }
  int irregular = 0;
  for (const auto& [v, d] : degree)
  {
    irregular += !boundary[v] && d != 4;
  }
  return irregular;
}

/// The boundary's sides by their end points (the smaller first).
std::set<std::array<double, 4>> BoundarySides(const MixedMesh& m)
{
  std::set<std::array<double, 4>> sides;
  for (const auto& [e, n] : Edges(m))
  {
    if (n == 1)
    {
      Vec2 a = m.Points[e.first], b = m.Points[e.second];
      if (b.x < a.x || (b.x == a.x && b.y < a.y))
      {
        std::swap(a, b);
      }
      sides.insert({ { a.x, a.y, b.x, b.y } });
    }
  }
  return sides;
}

bool Same(const MixedMesh& a, const MixedMesh& b)
{
  if (a.Points.size() != b.Points.size() || a.Quads != b.Quads || a.Triangles != b.Triangles)
  {
    return false;
  }
  for (size_t v = 0; v < a.Points.size(); ++v)
  {
    if (a.Points[v].x != b.Points[v].x || a.Points[v].y != b.Points[v].y)
    {
      return false;
    }
  }
  return true;
}

void CheckRepaired(const MixedMesh& before, const MixedMesh& after, int fixed, const char* what)
{
  AQM_CHECK(std::fabs(Area(after) - Area(before)) < 1e-9 * Area(before),
    what << ": the area stays " << Area(before) << ", got " << Area(after));
  AQM_CHECK(StrictlyConvex(after), what << ": every quad strictly convex, counter-clockwise");
  int overused = 0;
  std::set<int> used;
  for (const auto& [e, n] : Edges(after))
  {
    overused += n > 2;
    used.insert(e.first);
    used.insert(e.second);
  }
  AQM_CHECK(overused == 0, what << ": " << overused << " edges in more than two elements");
  AQM_CHECK(used.size() == after.Points.size(), what << ": every node in the mesh");
  AQM_CHECK(BoundarySides(after) == BoundarySides(before), what << ": the same boundary edges");
  bool fixedStay = static_cast<int>(after.Points.size()) >= fixed;
  for (int v = 0; fixedStay && v < fixed; ++v)
  {
    fixedStay = after.Points[v].x == before.Points[v].x && after.Points[v].y == before.Points[v].y;
  }
  AQM_CHECK(fixedStay, what << ": the fixed nodes keep their indices and places");
}

void Mesher(const std::string& dir, const char* file, int mode)
{
  const Problem pb = aqmcases::Read(dir, file, mode);
  QuadMesherSettings settings;
  settings.RepairDefects = false;
  const QuadMesh off = MeshQuads(*pb.Dom, *pb.Field, settings);
  settings.RepairDefects = true;
  const QuadMesh on = MeshQuads(*pb.Dom, *pb.Field, settings);
  const MeshQuality qoff = ComputeMeshQuality(off.Mesh, *pb.Field);
  const MeshQuality qon = ComputeMeshQuality(on.Mesh, *pb.Field);
  std::cout << file << ": defects " << on.Defects.Before << " -> " << on.Defects.After << " ("
            << on.Defects.Deleted << " deleted, " << on.Defects.Moved << " moved); irregular "
            << qoff.IrregularVertices << " -> " << qon.IrregularVertices << ", alignment "
            << qoff.AlignmentMedian << " / " << qoff.AlignmentP90 << " -> " << qon.AlignmentMedian
            << " / " << qon.AlignmentP90 << ", metric SJ min " << qoff.MetricJacobianMin << " -> "
            << qon.MetricJacobianMin << "\n";
  // The filter's property and summary: off, the core's mesh without the repair, point for point;
  // on (the default), the core's mesh with it and its report.
  for (const bool repair : { false, true })
  {
    vtkNew<vtkAnisotropicQuadMesher> mesher;
    mesher->SetInputData(aqmtest::ReadCase(dir, file));
    mesher->SetMetricMode(mode);
    mesher->SetDirectionArray("X2");
    mesher->SetSizeArray("BaseSize");
    mesher->SetAspectRatioArray("AspectRatio");
    if (!repair)
    {
      mesher->RepairDefectsOff();
    }
    mesher->Update();
    const QuadMesh& core = repair ? on : off;
    vtkUnstructuredGrid* mesh = mesher->GetOutput();
    double worst =
      mesh->GetNumberOfPoints() == static_cast<vtkIdType>(core.Mesh.Points.size()) ? 0.0 : 1e300;
    for (vtkIdType i = 0; worst < 1e300 && i < mesh->GetNumberOfPoints(); ++i)
    {
      const Vec2 w = pb.ToWorld(core.Mesh.Points[i]);
      double x[3];
      mesh->GetPoint(i, x);
      worst = std::max(worst, std::max(std::fabs(x[0] - w.x), std::fabs(x[1] - w.y)));
    }
    AQM_CHECK(worst < 1e-9,
      file << ": the filter's mesh " << (repair ? "with" : "without")
           << " the repair is the core's (points off by " << worst << ")");
    const std::string said = aqmtest::FieldString(mesh, "DefectRepair");
    AQM_CHECK(said == core.Defects.ToJson(), file << ": the filter's summary " << said);
  }
  const MeshValidity v = CheckMesh(on.Mesh, pb.Dom.get(), 30.0);
  AQM_CHECK(v.Valid(), file << ": " << v.Describe());
  AQM_CHECK(off.Defects.Before == 0 && off.Defects.Patches == 0,
    file << ": with the repair off, the report says none ran");
  AQM_CHECK(on.Defects.After <= on.Defects.Before, file << ": the repair adds no defect");
  if (on.Defects.After < on.Defects.Before)
  {
    AQM_CHECK(qon.IrregularVertices < qoff.IrregularVertices,
      file << ": fewer irregular vertices, " << qoff.IrregularVertices << " -> "
           << qon.IrregularVertices);
  }
  AQM_CHECK(qon.AlignmentMedian <= qoff.AlignmentMedian + 0.75,
    file << ": the alignment's median " << qoff.AlignmentMedian << " -> " << qon.AlignmentMedian);
  AQM_CHECK(qon.AlignmentP90 <= qoff.AlignmentP90 + 1.0,
    file << ": the alignment's 90th percentile " << qoff.AlignmentP90 << " -> "
         << qon.AlignmentP90);
}
}

/// The airfoil at sizes x0.5 (its trailing edge a sharp corner, sides 12 degrees apart): its worst
/// quad with the repair no worse than 0.03 below the one without (0.38 against 0.52 when patches
/// could reach the trailing edge). The relaxed edits, all near the leading edge, change the
/// smoothing's end at the trailing edge too: its worst quad there 0.54 to 0.51.
void SharpCorner(const std::string& dir)
{
  const Problem pb = aqmcases::Read(dir, "airfoil_layer.vtp", 2, 0.5);
  QuadMesherSettings settings;
  settings.RepairDefects = false;
  const MeshQuality off =
    ComputeMeshQuality(MeshQuads(*pb.Dom, *pb.Field, settings).Mesh, *pb.Field);
  settings.RepairDefects = true;
  const QuadMesh on = MeshQuads(*pb.Dom, *pb.Field, settings);
  const MeshQuality q = ComputeMeshQuality(on.Mesh, *pb.Field);
  std::cout << "airfoil x0.5: defects " << on.Defects.Before << " -> " << on.Defects.After
            << ", metric SJ min " << off.MetricJacobianMin << " -> " << q.MetricJacobianMin << "\n";
  AQM_CHECK(on.Defects.After < on.Defects.Before, "airfoil x0.5: the repair removes defects");
  AQM_CHECK(q.MetricJacobianMin >= off.MetricJacobianMin - 0.03,
    "airfoil x0.5: the worst quad " << off.MetricJacobianMin << " -> " << q.MetricJacobianMin);
}
int main(int argc, char* argv[])
{
  // 1. A node too many in a lattice of 8 x 6 cells.
  {
    const Vec2 extra{ 7.0, 3.5 }; // the middle of a cell's upper side, half way up to the next
    const Grid g = MakeGrid(8, 6, &extra);
    const MixedMesh before = QuadDominant(g);
    const int irregularBefore = SplitIrregular(before);
    MixedMesh after = before;
    const DefectRepairReport r = RepairLatticeDefects(after, g.Fixed, Lattice);
    const int irregularAfter = SplitIrregular(after);
    std::cout << "lattice with a node too many: " << before.Triangles.size() << " triangles, "
              << irregularBefore << " irregular vertices -> " << after.Triangles.size() << ", "
              << irregularAfter << " (report " << r.Before << " -> " << r.After << "; " << r.Deleted
              << " deleted, " << r.Moved << " moved, " << r.Patches << " patches)\n";
    AQM_CHECK(irregularBefore > 0, "lattice with a node too many: irregular vertices to repair");
    AQM_CHECK(r.Before == irregularBefore && r.After == irregularAfter,
      "the report counts the split's irregular vertices: "
        << r.Before << " / " << irregularBefore << ", " << r.After << " / " << irregularAfter);
    AQM_CHECK(irregularAfter == 0 && after.Triangles.empty(),
      "the lattice with a node too many repaired: " << irregularAfter << " irregular vertices, "
                                                    << after.Triangles.size() << " triangles");
    CheckRepaired(before, after, g.Fixed, "lattice with a node too many");
    MixedMesh again = before;
    RepairLatticeDefects(again, g.Fixed, Lattice);
    AQM_CHECK(Same(after, again), "the same input gives the same mesh");
  }
  // 1b. A crowded row: the middle row's seven inner nodes replaced by eight, evenly spaced. A
  // deletion alone leaves the row's sides uneven; relaxed, the row takes its lattice again.
  {
    Grid g = MakeGrid(8, 6, nullptr);
    const int row = g.Fixed + 2 * 7; // the third inner row (y = 3): 7 nodes, i = 1..7
    for (int i = 0; i < 7; ++i)
    {
      g.Points[row + i] = Vec2{ 16.0 * (i + 1) / 9.0, 3.0 };
    }
    g.Points.push_back(Vec2{ 16.0 * 8 / 9.0, 3.0 });
    const MixedMesh before = QuadDominant(g);
    DefectRepairOptions plain;
    plain.RelaxSweeps = 0;
    MixedMesh unrelaxed = before, relaxed = before;
    const DefectRepairReport u = RepairLatticeDefects(unrelaxed, g.Fixed, Lattice, plain);
    const DefectRepairReport r = RepairLatticeDefects(relaxed, g.Fixed, Lattice);
    std::cout << "crowded row: " << SplitIrregular(before) << " irregular vertices -> "
              << SplitIrregular(unrelaxed) << " without the relaxation (" << u.Deleted
              << " deleted, " << u.Moved << " moved), " << SplitIrregular(relaxed) << " with it ("
              << r.Deleted << " deleted, " << r.Moved << " moved, " << r.Patches << " patches)\n";
    double shortest = 1e300, longest = 0.0; // in cells
    for (const auto& [e, uses] : aqmtest::Edges(relaxed))
    {
      const Vec2 d = relaxed.Points[e.second] - relaxed.Points[e.first];
      const double length = 0.5 * Lattice(d).Length(d);
      shortest = std::min(shortest, length);
      longest = std::max(longest, length);
    }
    std::cout << "  relaxed: sides " << shortest << " to " << longest << " cells\n";
    AQM_CHECK(SplitIrregular(unrelaxed) > 0,
      "crowded row: no edit without the relaxation removes its defects");
    AQM_CHECK(SplitIrregular(relaxed) == 0 && relaxed.Triangles.empty() && r.After == 0,
      "crowded row, relaxed: " << SplitIrregular(relaxed) << " irregular vertices, "
                               << relaxed.Triangles.size() << " triangles");
    AQM_CHECK(shortest > 0.8 && longest < 1.25,
      "crowded row, relaxed: sides " << shortest << " to " << longest << " cells");
    CheckRepaired(before, relaxed, g.Fixed, "crowded row");
  }
  // 2. The lattice alone, and a repair skipped by its node limit.
  {
    const Grid g = MakeGrid(8, 6, nullptr);
    const MixedMesh before = QuadDominant(g);
    MixedMesh after = before;
    const DefectRepairReport r = RepairLatticeDefects(after, g.Fixed, Lattice);
    AQM_CHECK(r.Before == 0 && r.After == 0 && r.Patches == 0 && Same(before, after),
      "the lattice: nothing to repair, nothing changed (" << r.Patches << " patches)");
    const Vec2 extra{ 7.0, 3.5 };
    const Grid h = MakeGrid(8, 6, &extra);
    const MixedMesh defective = QuadDominant(h);
    MixedMesh skipped = defective;
    DefectRepairOptions options;
    options.MaxNodes = 0;
    const DefectRepairReport s = RepairLatticeDefects(skipped, h.Fixed, Lattice, options);
    AQM_CHECK(s.Skipped && s.Patches == 0 && s.After == s.Before && Same(defective, skipped),
      "past MaxNodes: skipped, the mesh unchanged");
  }
  // 3. The mesher.
  if (argc > 1)
  {
    Mesher(argv[1], "fig11_domain.vtp", 2);
    Mesher(argv[1], "holes_reentrant.vtp", 2);
    Mesher(argv[1], "shock_band.vtp", 2);
    SharpCorner(argv[1]);
  }
  return aqmtest::Finish("TestDefectRepair");
}
