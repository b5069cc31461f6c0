// Second-order cells (vtkAnisotropicQuadMesher's OutputCellType, Filters/Core/aqmQuadraticCells.h)
// on curved boundaries (the Figure 10 disk, the holes, the cylinder's wall-resolved layer of aspect
// ratio 50), 8-node and 9-node: every cell of the type asked, the corners those of the linear mesh
// (the same quality summary), one node per edge shared by the edge's cells, an interior edge's node
// at its midpoint, a boundary edge's on the input boundary between its ends (off the chord where
// the boundary curves), the centre the transfinite one, the Jacobian positive on a 7 x 7 grid of
// every cell (VTK's own shape functions), BoundaryLoop / BoundaryCurve of the new nodes; a core
// check that a side bulging too far folds its cell; bad settings are errors with empty output.
// Usage: TestQuadraticCells DATA_DIR
#include "aqmTest.h"

#include "Core/aqmDomain.h"
#include "Core/aqmQuadraticCells.h"
#include "vtkAnisotropicQuadMesher.h"
#include "vtkQuadMeshQuality.h"

#include "vtkBiQuadraticQuad.h"
#include "vtkCellType.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkQuadraticQuad.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace
{
struct Case
{
  const char* File;
  bool Tensors;
};

vtkSmartPointer<vtkUnstructuredGrid> Mesh(vtkPolyData* input, bool tensors, int cellType,
  std::string& errors, int mode = vtkAnisotropicQuadMesher::ALL_QUAD)
{
  vtkNew<vtkAnisotropicQuadMesher> mesher;
  aqmtest::ErrorCapture capture(mesher);
  mesher->SetInputData(input);
  if (tensors)
  {
    mesher->SetMetricMode(vtkAnisotropicQuadMesher::TENSOR);
    mesher->SetTensorArray("Metric");
  }
  else
  {
    mesher->SetMetricMode(vtkAnisotropicQuadMesher::DIRECTION_SIZE_ASPECT);
    mesher->SetDirectionArray("X2");
    mesher->SetSizeArray("BaseSize");
    mesher->SetAspectRatioArray("AspectRatio");
  }
  mesher->SetOutputCellType(cellType);
  mesher->SetOutputMode(mode);
  mesher->Update();
  errors = capture.Text;
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(mesher->GetOutput());
  return out;
}

/// The distance from p to the input's boundary polylines (its lines, or its polygons' edges used
/// once), and the extent of the input.
struct Boundary
{
  std::vector<std::array<double, 4>> Segments;
  double Extent = 1.0;
  explicit Boundary(vtkPolyData* input)
  {
    for (const auto& e : aqmtest::BoundarySegments(input))
    {
      double a[3], b[3];
      input->GetPoint(e.first, a);
      input->GetPoint(e.second, b);
      this->Segments.push_back({ a[0], a[1], b[0], b[1] });
    }
    double bounds[6];
    input->GetBounds(bounds);
    this->Extent = std::hypot(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  }
  double Distance(const double* p) const
  {
    double best = 1e300;
    for (const auto& s : this->Segments)
    {
      const double dx = s[2] - s[0], dy = s[3] - s[1];
      const double len2 = dx * dx + dy * dy;
      double t = len2 > 0.0 ? ((p[0] - s[0]) * dx + (p[1] - s[1]) * dy) / len2 : 0.0;
      t = std::max(0.0, std::min(1.0, t));
      best = std::min(best, std::hypot(p[0] - s[0] - t * dx, p[1] - s[1] - t * dy));
    }
    return best;
  }
};

void TestCase(const std::string& dataDir, const Case& c, int cellType)
{
  const std::string what =
    std::string(c.File) + (cellType == VTK_QUADRATIC_QUAD ? " quad8" : " quad9");
  vtkSmartPointer<vtkPolyData> input = aqmtest::ReadCase(dataDir, c.File);
  std::string errors, linearErrors;
  vtkSmartPointer<vtkUnstructuredGrid> linear = Mesh(input, c.Tensors, VTK_QUAD, linearErrors);
  vtkSmartPointer<vtkUnstructuredGrid> mesh = Mesh(input, c.Tensors, cellType, errors);
  const vtkIdType nc = mesh->GetNumberOfCells(), corners = linear->GetNumberOfPoints();
  AQM_CHECK(nc > 0 && nc == linear->GetNumberOfCells() && errors.find("rror") == std::string::npos,
    what << ": " << nc << " cells as the linear mesh's " << linear->GetNumberOfCells() << " "
         << errors);
  if (nc == 0 || nc != linear->GetNumberOfCells())
  {
    return;
  }
  const int size = cellType == VTK_QUADRATIC_QUAD ? 8 : 9;
  AQM_CHECK(
    aqmtest::FieldString(mesh, "MeshQuality") == aqmtest::FieldString(linear, "MeshQuality"),
    what << ": the quality summary of the linear mesh (the same corners)");
  vtkNew<vtkQuadMeshQuality> measure;
  measure->SetInputData(mesh);
  measure->Update();
  AQM_CHECK(aqmtest::FieldString(measure->GetOutput(), "MeshQuality") ==
      aqmtest::FieldString(linear, "MeshQuality"),
    what << ": vtkQuadMeshQuality on the second-order cells measures the corners' quads");
  const Boundary boundary(input);
  const double tol = 1e-9 * boundary.Extent;
  auto* curve = vtkIntArray::SafeDownCast(mesh->GetPointData()->GetArray("BoundaryCurve"));
  auto* loop = vtkIntArray::SafeDownCast(mesh->GetPointData()->GetArray("BoundaryLoop"));
  AQM_CHECK(curve && loop && curve->GetNumberOfValues() == mesh->GetNumberOfPoints() &&
      loop->GetNumberOfValues() == mesh->GetNumberOfPoints(),
    what << ": BoundaryCurve and BoundaryLoop at every point");
  if (!curve || !loop)
  {
    return;
  }
  // Edge -> (its node, cells using it, the directed uses).
  struct EdgeUse
  {
    vtkIdType Node = -1;
    int Uses = 0;
    bool SameNode = true;
    vtkIdType From = -1, To = -1;
  };
  std::map<std::pair<vtkIdType, vtkIdType>, EdgeUse> edges;
  int wrongType = 0, wrongCorners = 0, wrongCentre = 0, folded = 0, sameCorners = 0;
  std::vector<char> used(static_cast<size_t>(mesh->GetNumberOfPoints()), 0);
  vtkNew<vtkQuadraticQuad> quad8;
  vtkNew<vtkBiQuadraticQuad> quad9;
  vtkCell* shape = size == 8 ? static_cast<vtkCell*>(quad8) : static_cast<vtkCell*>(quad9);
  for (vtkIdType cell = 0; cell < nc; ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(cell, n, ids);
    wrongType += mesh->GetCellType(cell) != cellType || n != size;
    if (n != size)
    {
      continue;
    }
    vtkIdType ln;
    const vtkIdType* lids;
    linear->GetCellPoints(cell, ln, lids);
    bool same = ln == 4;
    for (int k = 0; k < 4 && same; ++k)
    {
      same = ids[k] == lids[k];
    }
    sameCorners += same;
    for (int k = 0; k < size; ++k)
    {
      wrongCorners += (k < 4) != (ids[k] < corners);
      used[ids[k]] = 1;
    }
    for (int k = 0; k < 4; ++k)
    {
      const vtkIdType a = ids[k], b = ids[(k + 1) % 4];
      EdgeUse& e = edges[{ std::min(a, b), std::max(a, b) }];
      e.SameNode = e.SameNode && (e.Node < 0 || e.Node == ids[4 + k]);
      e.Node = ids[4 + k];
      e.From = a;
      e.To = b;
      ++e.Uses;
    }
    double x[9][3];
    for (int k = 0; k < size; ++k)
    {
      mesh->GetPoint(ids[k], x[k]);
    }
    if (size == 9)
    {
      double cx = 0.0, cy = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        cx += 0.5 * x[4 + k][0] - 0.25 * x[k][0];
        cy += 0.5 * x[4 + k][1] - 0.25 * x[k][1];
      }
      wrongCentre += std::hypot(cx - x[8][0], cy - x[8][1]) > tol;
    }
    // The Jacobian with VTK's shape functions (parametric coordinates in [0, 1]^2).
    bool positive = true;
    for (int i = 0; i <= 6; ++i)
    {
      for (int j = 0; j <= 6; ++j)
      {
        const double pc[3] = { i / 6.0, j / 6.0, 0.0 };
        double d[18];
        shape->InterpolateDerivs(pc, d);
        double xr = 0.0, yr = 0.0, xs = 0.0, ys = 0.0;
        for (int k = 0; k < size; ++k)
        {
          xr += d[k] * x[k][0];
          yr += d[k] * x[k][1];
          xs += d[size + k] * x[k][0];
          ys += d[size + k] * x[k][1];
        }
        positive = positive && xr * ys - yr * xs > 0.0;
      }
    }
    folded += !positive;
  }
  int notShared = 0, interiorOff = 0, boundaryOff = 0, notBetween = 0, offChord = 0,
      wrongLabels = 0, boundaryEdges = 0;
  for (const auto& [key, e] : edges)
  {
    notShared += !e.SameNode || e.Uses > 2;
    double a[3], b[3], m[3];
    mesh->GetPoint(key.first, a);
    mesh->GetPoint(key.second, b);
    mesh->GetPoint(e.Node, m);
    const double mx = 0.5 * (a[0] + b[0]), my = 0.5 * (a[1] + b[1]);
    const double off = std::hypot(m[0] - mx, m[1] - my),
                 length = std::hypot(b[0] - a[0], b[1] - a[1]);
    if (e.Uses == 2)
    {
      interiorOff += off > 1e-12 * boundary.Extent;
      wrongLabels += curve->GetValue(e.Node) != 0 || loop->GetValue(e.Node) != 0;
      continue;
    }
    ++boundaryEdges;
    boundaryOff += boundary.Distance(m) > tol;
    // Between its ends along the edge, near its middle.
    const double along =
      ((m[0] - a[0]) * (b[0] - a[0]) + (m[1] - a[1]) * (b[1] - a[1])) / (length * length);
    notBetween += !(along > 0.25 && along < 0.75 && off < 0.5 * length);
    offChord += off > 1e-6 * length;
    wrongLabels += curve->GetValue(e.Node) != curve->GetValue(e.From) ||
      loop->GetValue(e.Node) != loop->GetValue(e.From);
  }
  const size_t expectedPoints = static_cast<size_t>(corners) + edges.size() + (size == 9 ? nc : 0);
  int unused = 0;
  for (char u : used)
  {
    unused += !u;
  }
  AQM_CHECK(wrongType == 0 && wrongCorners == 0 && sameCorners == nc,
    what << ": every cell " << size << " nodes of type " << cellType << ", its corners the linear "
         << "mesh's (" << wrongType << ", " << wrongCorners << ", " << sameCorners << ")");
  AQM_CHECK(static_cast<size_t>(mesh->GetNumberOfPoints()) == expectedPoints && unused == 0,
    what << ": " << mesh->GetNumberOfPoints() << " points, the corners, one per edge"
         << (size == 9 ? " and one per cell" : "") << " (" << expectedPoints << "), all used");
  AQM_CHECK(notShared == 0, what << ": each edge's node shared by its cells (" << notShared << ")");
  AQM_CHECK(
    interiorOff == 0, what << ": interior edges' nodes at their midpoints (" << interiorOff << ")");
  AQM_CHECK(boundaryOff == 0 && notBetween == 0,
    what << ": boundary edges' nodes on the input boundary between their ends (" << boundaryOff
         << " off it, " << notBetween << " not between, of " << boundaryEdges << ")");
  AQM_CHECK(offChord > 0, what << ": some boundary nodes off their chords (" << offChord << ")");
  AQM_CHECK(wrongCentre == 0, what << ": centres the transfinite ones (" << wrongCentre << ")");
  AQM_CHECK(folded == 0, what << ": the Jacobian positive on every cell (" << folded << " folded)");
  AQM_CHECK(
    wrongLabels == 0, what << ": new nodes' BoundaryCurve / BoundaryLoop (" << wrongLabels << ")");
}

/// The core: the unit square's bottom side notched up to a vertex v: its node half way along the
/// notch (by arc length), and the quad folded where the notch leans far to one side (v = (0.1,
/// 0.9): the side's tangent at the corner turns past the left side), not where it is shallow.
void TestFold()
{
  for (const aqm::Vec2 v : { aqm::Vec2{ 0.5, 0.2 }, aqm::Vec2{ 0.1, 0.9 } })
  {
    const aqm::Domain domain({ { { 0, 0 }, v, { 1, 0 }, { 1, 1 }, { 0, 1 } } });
    aqm::MixedMesh mesh;
    mesh.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    mesh.Quads = { { 0, 1, 2, 3 } };
    const double first = std::hypot(v.x, v.y), second = std::hypot(1.0 - v.x, v.y);
    const double half = 0.5 * (first + second);
    const aqm::Vec2 expected = half <= first
      ? (half / first) * v
      : v + ((half - first) / second) * aqm::Vec2{ 1.0 - v.x, -v.y };
    const bool folds = v.y > 0.5;
    for (const bool centres : { false, true })
    {
      const aqm::QuadraticQuads q = aqm::MakeQuadraticQuads(mesh, domain, centres);
      const aqm::Vec2 bottom = q.Points[q.Quads[0][4]];
      AQM_CHECK(std::hypot(bottom.x - expected.x, bottom.y - expected.y) < 1e-12,
        "notch at (" << v.x << ", " << v.y << "): the bottom node half way along it (" << bottom.x
                     << ", " << bottom.y << ")");
      AQM_CHECK(q.FoldedCells == (folds ? 1 : 0),
        "notch at (" << v.x << ", " << v.y << ")" << (centres ? " quad9" : " quad8") << ": "
                     << q.FoldedCells << " folded");
    }
  }
  // The same square with its loop stored clockwise (the domain on the loop's right): every
  // edge's node half way along the side it is on.
  {
    const aqm::Domain domain({ { { 0, 1 }, { 1, 1 }, { 1, 0 }, { 0.5, 0.2 }, { 0, 0 } } });
    aqm::MixedMesh mesh;
    mesh.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    mesh.Quads = { { 0, 1, 2, 3 } };
    const aqm::QuadraticQuads q = aqm::MakeQuadraticQuads(mesh, domain, false);
    const aqm::Vec2 want[4] = { { 0.5, 0.2 }, { 1, 0.5 }, { 0.5, 1 }, { 0, 0.5 } };
    int right = 0;
    for (int k = 0; k < 4; ++k)
    {
      const aqm::Vec2 p = q.Points[q.Quads[0][4 + k]];
      right += std::hypot(p.x - want[k].x, p.y - want[k].y) < 1e-12;
    }
    AQM_CHECK(right == 4 && q.FoldedCells == 0,
      "a clockwise loop: the four edges' nodes half way along their sides (" << right << ")");
  }
  aqm::MixedMesh withTriangle;
  withTriangle.Points = { { 0, 0 }, { 1, 0 }, { 0, 1 } };
  withTriangle.Triangles = { { 0, 1, 2 } };
  std::string message;
  try
  {
    aqm::MakeQuadraticQuads(withTriangle, aqm::Domain({ { { 0, 0 }, { 1, 0 }, { 0, 1 } } }), false);
  }
  catch (const std::exception& e)
  {
    message = e.what();
  }
  AQM_CHECK(
    message.find("all-quad") != std::string::npos, "triangles: an error (" << message << ")");
}

void TestBadSettings(const std::string& dataDir)
{
  vtkSmartPointer<vtkPolyData> input = aqmtest::ReadCase(dataDir, "fig10_disk.vtp");
  std::string errors;
  auto mesh =
    Mesh(input, false, VTK_QUADRATIC_QUAD, errors, vtkAnisotropicQuadMesher::QUAD_DOMINANT);
  AQM_CHECK(mesh->GetNumberOfCells() == 0 && errors.find("ALL_QUAD") != std::string::npos,
    "quadratic cells in the quad-dominant mode: an error, empty output (" << errors << ")");
  mesh = Mesh(input, false, VTK_TRIANGLE, errors);
  AQM_CHECK(mesh->GetNumberOfCells() == 0 && errors.find("OutputCellType 5") != std::string::npos,
    "OutputCellType VTK_TRIANGLE: an error, empty output (" << errors << ")");
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestQuadraticCells DATA_DIR\n";
    return 2;
  }
  TestFold();
  for (const Case& c : { Case{ "fig10_disk.vtp", false }, Case{ "holes_reentrant.vtp", false },
         Case{ "cylinder_layer.vtp", false } })
  {
    for (const int type : { VTK_QUADRATIC_QUAD, VTK_BIQUADRATIC_QUAD })
    {
      TestCase(argv[1], c, type);
    }
  }
  TestBadSettings(argv[1]);
  return aqmtest::Finish("TestQuadraticCells");
}
