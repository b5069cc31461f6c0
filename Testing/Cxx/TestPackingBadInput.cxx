// Bad input never crashes, hangs or half-writes: each case below either packs correctly or stops
// with a clear error (checked by a keyword) and an empty output.
#include "aqmTest.h"
#include "vtkAnisotropicQuadMesher.h"
#include "vtkRectanglePacking.h"
#include "vtkUnstructuredGrid.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <cmath>
#include <functional>
#include <limits>

namespace
{
vtkSmartPointer<vtkPolyData> Square(double offset = 0.0, double scale = 1.0)
{
  return aqmtest::MakePolyData(
    { { offset, offset, 0 }, { offset + scale, offset, 0 }, { offset + scale, offset + scale, 0 },
      { offset, offset + scale, 0 } },
    { { 0, 1, 2, 3 } }, {});
}

void AddTensor(vtkPolyData* pd, const char* name, int comps,
  std::function<void(vtkIdType, double*)> f, bool onCells = false)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(comps);
  const vtkIdType n = onCells ? pd->GetNumberOfCells() : pd->GetNumberOfPoints();
  a->SetNumberOfTuples(n);
  std::vector<double> t(comps);
  for (vtkIdType i = 0; i < n; ++i)
  {
    f(i, t.data());
    a->SetTuple(i, t.data());
  }
  if (onCells)
  {
    pd->GetCellData()->AddArray(a);
  }
  else
  {
    pd->GetPointData()->AddArray(a);
  }
}

void Iso(vtkIdType, double* t)
{
  const double m[9] = { 100, 0, 0, 0, 100, 0, 0, 0, 1 };
  std::copy(m, m + 9, t);
}

/// Which filter the cases run through.
bool UseMesher = false;

vtkSmartPointer<vtkAnisotropicMeshingBase> MakeFilter()
{
  if (UseMesher)
  {
    return vtkSmartPointer<vtkAnisotropicQuadMesher>::New();
  }
  return vtkSmartPointer<vtkRectanglePacking>::New();
}

/// The packed cells (the only output of vtkRectanglePacking, port 1 of the mesher).
vtkPolyData* Packed(vtkAnisotropicMeshingBase* f)
{
  return vtkPolyData::SafeDownCast(f->GetOutputDataObject(UseMesher ? 1 : 0));
}

/// Runs the filter; expects an error containing `keyword` and an empty output.
void ExpectError(const char* what, vtkPolyData* pd, const std::string& keyword,
  std::function<void(vtkAnisotropicMeshingBase*)> setup = nullptr)
{
  vtkSmartPointer<vtkAnisotropicMeshingBase> f = MakeFilter();
  aqmtest::ErrorCapture errors(f);
  f->SetInputData(pd);
  f->SetUniformSize(0.1);
  if (setup)
  {
    setup(f);
  }
  f->Update();
  AQM_CHECK(errors.Count > 0, what << ": an error is reported");
  AQM_CHECK(errors.Text.find(keyword) != std::string::npos,
    what << ": the error names the problem ('" << keyword << "'), got: " << errors.Text);
  AQM_CHECK(Packed(f)->GetNumberOfPoints() == 0 && Packed(f)->GetNumberOfCells() == 0,
    what << ": the output is empty");
  if (UseMesher)
  {
    auto* mesh = vtkUnstructuredGrid::SafeDownCast(f->GetOutputDataObject(0));
    AQM_CHECK(mesh->GetNumberOfPoints() == 0 && mesh->GetNumberOfCells() == 0,
      what << ": the mesh is empty");
  }
}

/// Runs the filter; expects no error and a packing of the unit square scaled by `scale`.
vtkIdType ExpectWorks(const char* what, vtkPolyData* pd, double size,
  std::function<void(vtkAnisotropicMeshingBase*)> setup = nullptr)
{
  vtkSmartPointer<vtkAnisotropicMeshingBase> f = MakeFilter();
  aqmtest::ErrorCapture errors(f);
  f->SetInputData(pd);
  f->SetUniformSize(size);
  if (setup)
  {
    setup(f);
  }
  f->Update();
  AQM_CHECK(errors.Count == 0, what << ": no error, got: " << errors.Text);
  const vtkIdType n = Packed(f)->GetNumberOfVerts();
  if (UseMesher)
  {
    auto* mesh = vtkUnstructuredGrid::SafeDownCast(f->GetOutputDataObject(0));
    AQM_CHECK(mesh->GetNumberOfCells() > 0, what << ": a mesh");
  }
  AQM_CHECK(n > 0, what << ": nodes are packed");
  double b[6];
  pd->GetBounds(b);
  vtkPoints* p = Packed(f)->GetPoints();
  for (vtkIdType i = 0; p && i < n; ++i)
  {
    double x[3];
    p->GetPoint(i, x);
    const double tol = 1e-12 * std::max(std::fabs(b[0]), std::fabs(b[1])) + 1e-9 * (b[1] - b[0]);
    AQM_CHECK(x[0] >= b[0] - tol && x[0] <= b[1] + tol && x[1] >= b[2] - tol && x[1] <= b[3] + tol,
      what << ": node " << i << " inside the square");
  }
  return n;
}
}

int main(int argc, char* argv[])
{
  UseMesher = argc > 1 && std::string(argv[1]) == "mesher";
  static const double nan = std::numeric_limits<double>::quiet_NaN();
  static const double inf = std::numeric_limits<double>::infinity();

  ExpectError("empty input", vtkNew<vtkPolyData>().GetPointer(), "empty");
  ExpectError("points only",
    aqmtest::MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, {}, {}), "empty");
  {
    auto pd = aqmtest::MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, {}, {});
    vtkNew<vtkCellArray> verts;
    for (vtkIdType i = 0; i < 3; ++i)
    {
      verts->InsertNextCell(1, &i);
    }
    pd->SetVerts(verts);
    ExpectError("no 2D cells and no loops", pd, "no 2D cells and no closed loops");
  }
  ExpectError("open polyline",
    aqmtest::MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 } }, {}, { { 0, 1, 2 } }), "open");
  // A fan of four triangles whose centre lies outside the square: its cells overlap.
  ExpectError("folded background mesh",
    aqmtest::MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 1.5, 0.5, 0 } },
      { { 0, 1, 4 }, { 1, 2, 4 }, { 2, 3, 4 }, { 3, 0, 4 } }, {}),
    "fold over at the edge from point");
  ExpectError("self-intersecting loop",
    aqmtest::MakePolyData(
      { { 0, 0, 0 }, { 2, 2, 0 }, { 2, 0, 0 }, { 0, 1, 0 } }, {}, { { 0, 1, 2, 3, 0 } }),
    "intersects itself");
  ExpectError("crossing loops",
    aqmtest::MakePolyData({ { 0, 0, 0 }, { 2, 0, 0 }, { 2, 2, 0 }, { 0, 2, 0 }, { 1, 1, 0 },
                            { 3, 1, 0 }, { 3, 3, 0 }, { 1, 3, 0 } },
      {}, { { 0, 1, 2, 3, 0 }, { 4, 5, 6, 7, 4 } }),
    "cross");
  ExpectError("zero area",
    aqmtest::MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } }, {}, { { 0, 1, 2, 0 } }), "");
  ExpectError("all points equal",
    aqmtest::MakePolyData({ { 1, 1, 0 }, { 1, 1, 0 }, { 1, 1, 0 } }, { { 0, 1, 2 } }, {}),
    "zero area");
  ExpectError("off the XY plane",
    aqmtest::MakePolyData(
      { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0.5 }, { 0, 1, 0 } }, { { 0, 1, 2, 3 } }, {}),
    "not planar");
  ExpectError("NaN coordinate",
    aqmtest::MakePolyData({ { 0, 0, 0 }, { 1, nan, 0 }, { 1, 1, 0 } }, { { 0, 1, 2 } }, {}), "NaN");
  ExpectError("infinite coordinate",
    aqmtest::MakePolyData({ { 0, 0, 0 }, { inf, 0, 0 }, { 1, 1, 0 } }, { { 0, 1, 2 } }, {}),
    "infinite");

  auto tensorMode = [](const char* name)
  {
    return [name](vtkAnisotropicMeshingBase* f)
    {
      f->SetMetricMode(vtkRectanglePacking::TENSOR);
      f->SetTensorArray(name);
    };
  };
  ExpectError("missing tensor array", Square(), "no point array named 'M'", tensorMode("M"));
  {
    auto pd = Square();
    AddTensor(pd, "M", 4,
      [](vtkIdType, double* t)
      {
        t[0] = t[3] = 1;
        t[1] = t[2] = 0;
      });
    ExpectError("tensor of 4 components", pd, "4 components", tensorMode("M"));
  }
  {
    auto pd = Square();
    AddTensor(pd, "M", 9, Iso, true);
    ExpectError("tensor on cells", pd, "cell data", tensorMode("M"));
  }
  {
    auto pd = Square();
    AddTensor(pd, "M", 9,
      [](vtkIdType i, double* t)
      {
        Iso(i, t);
        if (i == 2)
          t[4] = nan;
      });
    ExpectError("NaN tensor", pd, "point 2", tensorMode("M"));
  }
  {
    auto pd = Square();
    AddTensor(pd, "M", 9,
      [](vtkIdType i, double* t)
      {
        Iso(i, t);
        if (i == 1)
          t[0] = inf;
      });
    ExpectError("infinite tensor", pd, "infinite", tensorMode("M"));
  }
  {
    auto pd = Square();
    AddTensor(pd, "M", 9,
      [](vtkIdType i, double* t)
      {
        Iso(i, t);
        if (i == 3)
          t[4] = -1;
      });
    ExpectError("negative tensor", pd, "not positive definite", tensorMode("M"));
  }
  {
    auto pd = Square();
    AddTensor(pd, "M", 9,
      [](vtkIdType i, double* t)
      {
        Iso(i, t);
        if (i == 0)
          t[1] = 5;
      });
    ExpectError("non-symmetric tensor", pd, "not symmetric", tensorMode("M"));
  }
  {
    auto pd = Square();
    AddTensor(pd, "M", 6,
      [](vtkIdType, double* t)
      {
        t[0] = 100;
        t[1] = 100;
        t[2] = 1;
        t[3] = 200;
        t[4] = t[5] = 0;
      });
    ExpectError("indefinite 6-component tensor", pd, "not positive definite", tensorMode("M"));
  }
  {
    auto pd = Square();
    AddTensor(pd, "X2", 3,
      [](vtkIdType, double* t)
      {
        t[0] = 0;
        t[1] = 1;
        t[2] = 0;
      });
    AddTensor(pd, "h", 1, [](vtkIdType i, double* t) { t[0] = i == 2 ? 0.0 : 0.1; });
    AddTensor(pd, "a", 1, [](vtkIdType i, double* t) { t[0] = i == 1 ? 0.5 : 2.0; });
    auto dsa = [](const char* size, const char* aspect)
    {
      return [=](vtkAnisotropicMeshingBase* f)
      {
        f->SetMetricMode(vtkRectanglePacking::DIRECTION_SIZE_ASPECT);
        f->SetDirectionArray("X2");
        f->SetSizeArray(size);
        f->SetAspectRatioArray(aspect);
      };
    };
    ExpectError("size <= 0", pd, "size at point 2", dsa("h", "(constant)"));
    ExpectError("aspect < 1", pd, "aspect ratio at point 1", dsa("(constant)", "a"));
    ExpectError("missing direction", pd, "no point array named 'D'",
      [](vtkAnisotropicMeshingBase* f)
      {
        f->SetMetricMode(vtkRectanglePacking::DIRECTION_SIZE_ASPECT);
        f->SetDirectionArray("D");
      });
  }
  ExpectError("node count over the limit", Square(), "more than the limit",
    [](vtkAnisotropicMeshingBase* f) { f->SetUniformSize(1e-4); });
  // Properties that are not numbers: the clamping setters keep NaN.
  ExpectError("NaN feature angle", Square(), "FeatureAngle is not a number",
    [](vtkAnisotropicMeshingBase* f) { f->SetFeatureAngle(nan); });
  ExpectError("NaN boundary turn", Square(), "MaximumBoundaryTurn is not a number",
    [](vtkAnisotropicMeshingBase* f) { f->SetMaximumBoundaryTurn(nan); });
  ExpectError("NaN sagitta ratio", Square(), "BoundarySagittaRatio is not a number",
    [](vtkAnisotropicMeshingBase* f) { f->SetBoundarySagittaRatio(nan); });
  ExpectError("NaN uniform angle", Square(), "UniformAngle is not a number",
    [](vtkAnisotropicMeshingBase* f) { f->SetUniformAngle(nan); });
  if (UseMesher)
  {
    ExpectError("NaN valence cost", Square(), "ValenceCost is not a number",
      [](vtkAnisotropicMeshingBase* f)
      { static_cast<vtkAnisotropicQuadMesher*>(f)->SetValenceCost(nan); });
  }
  // A size valid as given whose tensor underflows to zero on the domain.
  ExpectError("size out of double range", Square(), "leaves double precision's range",
    [](vtkAnisotropicMeshingBase* f) { f->SetUniformSize(1e200); });
  ExpectError("node count over a set limit", Square(), "nodes",
    [](vtkAnisotropicMeshingBase* f)
    {
      f->SetUniformSize(0.01);
      f->SetMaximumNumberOfNodes(100);
    });

  // Far from the origin and tiny: these must work, and give the same packing as the unit square.
  const vtkIdType reference = ExpectWorks("unit square", Square(), 0.1);
  // A direction is a direction however long: components of 1e-300 and 1e300 (their squares
  // under- and overflow) give the unit vector's mesh.
  for (const double scale : { 1e-300, 1e300 })
  {
    auto pd = Square();
    AddTensor(pd, "X2", 3,
      [=](vtkIdType, double* t)
      {
        t[0] = 0.6 * scale;
        t[1] = 0.8 * scale;
        t[2] = 0;
      });
    const vtkIdType n = ExpectWorks("direction vectors of length 1e-300 or 1e300", pd, 0.1,
      [](vtkAnisotropicMeshingBase* f)
      {
        f->SetMetricMode(vtkRectanglePacking::DIRECTION_SIZE_ASPECT);
        f->SetDirectionArray("X2");
        f->SetSizeArray("(constant)");
        f->SetAspectRatioArray("(constant)");
        f->SetUniformAspectRatio(2.0);
      });
    AQM_CHECK(n > 10, "a direction of any length: a packing, " << n << " nodes");
  }
  const vtkIdType offset = ExpectWorks("square offset by 1e9", Square(1e9), 0.1);
  const vtkIdType tiny = ExpectWorks("square scaled by 1e-9", Square(0.0, 1e-9), 1e-10);
  // Round-off differs, and the population control may decide one node either way.
  AQM_CHECK(std::abs(offset - reference) <= 0.1 * reference,
    "offset 1e9 gives the node count of the unit square: " << offset << " vs " << reference);
  AQM_CHECK(std::abs(tiny - reference) <= 0.1 * reference,
    "scale 1e-9 gives the node count of the unit square: " << tiny << " vs " << reference);
  return aqmtest::Finish(UseMesher ? "TestPackingBadInput mesher" : "TestPackingBadInput");
}
