// Axes for isotropic regions (aqmCrossField.h): where the field leaves the metric alone, that the
// isotropic tensors follow the metric's axes and the boundary's tangent, smoothly, with their sizes
// kept, and what it is for (the cylinder's far field).
#include "Core/aqmCrossField.h"
#include "Core/aqmMeshCheck.h"
#include "Core/aqmMeshQuality.h"
#include "Core/aqmQuadMesher.h"
#include "aqmBundledCases.h"
#include "aqmTest.h"

#include "vtkAnisotropicQuadMesher.h"
#include "vtkFieldData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>

using namespace aqm;

namespace
{
Loop Circle(double r, int n)
{
  Loop l;
  for (int k = 0; k < n; ++k)
  {
    const double a = 2 * M_PI * k / n;
    l.push_back({ r * std::cos(a), r * std::sin(a) });
  }
  return l;
}

/// Angle (degrees, in [0, 45]) between the cross of direction d and that of direction e.
double CrossAngle(Vec2 d, Vec2 e)
{
  double a = std::fabs(std::atan2(Cross(e, d), Dot(e, d))) * 180.0 / M_PI;
  a = std::fmod(a, 90.0);
  return std::min(a, 90.0 - a);
}

/// Anisotropic (aspect 4, long side tangential) inside r < 1, isotropic of size 0.1 beyond, the
/// isotropic tensors composed from radial axes as a user's data would be (their xy term is
/// rounding noise, so their decomposition's axes are arbitrary).
class LayerField : public MetricField
{
public:
  Metric At(Vec2 p) const override
  {
    const double r = Norm(p);
    Frame f;
    f.e2 = (1.0 / r) * p;
    f.e1 = { -f.e2.y, f.e2.x };
    f.h2 = r < 1.0 ? 0.1 * r : 0.1;
    f.h1 = r < 1.0 ? 4.0 * f.h2 : 0.1;
    return Compose(f);
  }
};

/// Aspect 3 at 30 degrees inside the unit disk, isotropic (exactly) outside.
class PatchField : public MetricField
{
public:
  Metric At(Vec2 p) const override
  {
    if (Norm(p) < 1.0)
    {
      return FromDirectionSizeAspect({ -std::sin(M_PI / 6), std::cos(M_PI / 6) }, 0.1, 3.0);
    }
    return Metric{ 100.0, 0.0, 100.0 };
  }
};

/// Aspect 3 at 30 degrees in a strip along the bottom of the square [-4, 4]^2 one grid cell high
/// (the grid's cells are 0.04), isotropic above it.
class StripField : public MetricField
{
public:
  Metric At(Vec2 p) const override
  {
    if (p.y < -3.95)
    {
      return FromDirectionSizeAspect({ -std::sin(M_PI / 6), std::cos(M_PI / 6) }, 0.1, 3.0);
    }
    return Metric{ 100.0, 0.0, 100.0 };
  }
};

class UniformField : public MetricField
{
public:
  explicit UniformField(Metric m)
    : M(m)
  {
  }
  Metric At(Vec2) const override { return this->M; }
  Metric M;
};

/// Share of the edges with their midpoint beyond radius r0 (world units; the mesh in pb's internal
/// coordinates) within 10 degrees of the radial cross.
double RadialShare(const MixedMesh& m, const Problem& pb, double r0)
{
  int n = 0, aligned = 0;
  for (const auto& q : m.Quads)
  {
    for (int j = 0; j < 4; ++j)
    {
      const Vec2 a = pb.ToWorld(m.Points[q[j]]), b = pb.ToWorld(m.Points[q[(j + 1) % 4]]);
      const Vec2 c = 0.5 * (a + b);
      if (Norm(c) > r0)
      {
        ++n;
        aligned += CrossAngle(b - a, c) <= 10.0;
      }
    }
  }
  return n ? static_cast<double>(aligned) / n : 0.0;
}
}

int main(int argc, char* argv[])
{
  const Domain annulus({ Circle(2.0, 200), Circle(0.5, 100) });

  // A field with axes everywhere, and one isotropic everywhere, come back themselves.
  {
    auto* base = new UniformField(FromDirectionSizeAspect({ 0, 1 }, 0.1, 2.0));
    CrossFieldReport report;
    auto field = OrientIsotropicRegions(annulus, std::unique_ptr<MetricField>(base), &report);
    AQM_CHECK(field.get() == base && report.IsotropicNodes == 0 && report.GridNodes > 1000,
      "anisotropic everywhere: the field itself, " << report.IsotropicNodes << " of "
                                                   << report.GridNodes << " isotropic");
    auto* iso = new UniformField(Metric{ 100.0, 0.0, 100.0 });
    auto same = OrientIsotropicRegions(annulus, std::unique_ptr<MetricField>(iso), &report);
    AQM_CHECK(same.get() == iso && report.IsotropicNodes == report.GridNodes,
      "isotropic everywhere: the field itself (a Cartesian lattice)");
  }

  // The layer's far field: radial axes (the inner ring's, and the outer circle's tangent), the
  // size kept, still isotropic to the tolerance; the ring's own tensors unchanged bit for bit.
  {
    LayerField base;
    int arbitrary = 0;
    for (int k = 0; k < 100; ++k)
    {
      const double a = 0.0731 + 2 * M_PI * k / 100, r = 1.1 + 0.8 * (k % 10) / 9.0;
      const Vec2 p{ r * std::cos(a), r * std::sin(a) };
      arbitrary += CrossAngle(Decompose(base.At(p)).e1, p) > 1.0;
    }
    // The premise: without the field the axes there are noise.
    AQM_CHECK(arbitrary > 30,
      "the far field's own axes should be arbitrary, " << arbitrary << " of 100 off");
    CrossFieldReport report;
    vtkSMPTools::SetBackend("STDThread");
    vtkSMPTools::Initialize(2);
    auto field =
      OrientIsotropicRegions(annulus, std::unique_ptr<MetricField>(new LayerField), &report);
    AQM_CHECK(report.IsotropicNodes > 0 && report.IsotropicNodes < report.GridNodes &&
        report.Iterations > 1,
      "a report: " << report.IsotropicNodes << " of " << report.GridNodes << ", "
                   << report.Iterations << " sweeps");
    double worst = 0.0, sizeError = 0.0;
    bool isotropic = true, same = true;
    for (int k = 0; k < 400; ++k)
    {
      const double a = 0.0731 + 2 * M_PI * k / 400, r = 0.55 + 1.4 * (k % 20) / 19.0;
      const Vec2 p{ r * std::cos(a), r * std::sin(a) };
      const Metric m = field->At(p), b = base.At(p);
      const Frame f = Decompose(m), g = Decompose(b);
      if (r < 0.98)
      {
        same = same && m.xx == b.xx && m.xy == b.xy && m.yy == b.yy;
        continue;
      }
      if (r <= 1.0)
      {
        continue;
      }
      worst = std::max(worst, CrossAngle(f.e1, p));
      isotropic = isotropic && f.Isotropic() && f.h1 != f.h2;
      sizeError = std::max(sizeError, std::fabs(std::sqrt(f.h1 * f.h2) / g.h1 - 1.0));
    }
    AQM_CHECK(same, "tensors with axes are returned as they are");
    AQM_CHECK(worst < 1.0, "the far field's axes should be radial, worst " << worst << " deg");
    AQM_CHECK(isotropic, "oriented tensors stay isotropic to the tolerance (and are not exact)");
    AQM_CHECK(sizeError < 1e-12, "the size kept, error " << sizeError);

    // Deterministic for any thread count (the grid's metric is sampled in parallel; the field above
    // on two threads).
    vtkSMPTools::Initialize(1);
    auto again = OrientIsotropicRegions(annulus, std::unique_ptr<MetricField>(new LayerField));
    vtkSMPTools::Initialize(2);
    bool equal = true;
    for (int k = 0; k < 50; ++k)
    {
      const Vec2 p{ 1.5 * std::cos(0.3 * k), 1.5 * std::sin(0.3 * k) };
      const Metric m = field->At(p), n = again->At(p);
      equal = equal && m.xx == n.xx && m.xy == n.xy && m.yy == n.yy;
    }
    AQM_CHECK(equal, "the same field on 1 thread as on 2");
  }

  // Both kinds of data: in a square around a patch at 30 degrees, the axes follow the patch next
  // to it and the square's sides next to them, and turn in between.
  {
    const Domain square({ Loop{ { -4, -4 }, { 4, -4 }, { 4, 4 }, { -4, 4 } } });
    auto field = OrientIsotropicRegions(square, std::unique_ptr<MetricField>(new PatchField));
    const Vec2 at30{ std::cos(M_PI / 6), std::sin(M_PI / 6) };
    double nearPatch = 0.0, nearSide = 0.0;
    for (int k = 0; k < 36; ++k)
    {
      const double a = 2 * M_PI * k / 36;
      nearPatch = std::max(nearPatch,
        CrossAngle(Decompose(field->At({ 1.06 * std::cos(a), 1.06 * std::sin(a) })).e1, at30));
      const double t = -3.5 + 7.0 * k / 35;
      for (const Vec2 p : { Vec2{ t, -3.97 }, Vec2{ t, 3.97 }, Vec2{ -3.97, t }, Vec2{ 3.97, t } })
      {
        nearSide = std::max(nearSide, CrossAngle(Decompose(field->At(p)).e1, { 1, 0 }));
      }
    }
    const double between = CrossAngle(Decompose(field->At({ 2.5, 0.0 })).e1, { 1, 0 });
    AQM_CHECK(nearPatch < 4.0, "next to the patch, its axes: worst " << nearPatch << " deg");
    AQM_CHECK(nearSide < 4.0, "next to the sides, theirs: worst " << nearSide << " deg");
    AQM_CHECK(between > 3.0 && between < 27.0, "half way, in between: " << between << " deg");
  }

  // Where the metric has axes on the boundary, they win over the tangent: the strip's nodes next
  // to the bottom side hold 30 degrees, and the isotropic region just above follows them.
  {
    const Domain square({ Loop{ { -4, -4 }, { 4, -4 }, { 4, 4 }, { -4, 4 } } });
    auto field = OrientIsotropicRegions(square, std::unique_ptr<MetricField>(new StripField));
    const Vec2 at30{ std::cos(M_PI / 6), std::sin(M_PI / 6) };
    const double above = CrossAngle(Decompose(field->At({ 0.0, -3.9 })).e1, at30);
    AQM_CHECK(above < 5.0, "above the strip, its axes: " << above << " deg off 30");
  }

  // What it is for: the cylinder's far field (isotropic beyond 0.6 from the wall) in rings that
  // continue the layer's, where without it grains of x-axis and of radial lattice met.
  if (argc > 1)
  {
    double share[2] = { 0, 0 }, irregular[2] = { 0, 0 };
    for (int orient = 0; orient < 2; ++orient)
    {
      const Problem pb = aqmcases::Read(
        argv[1], "cylinder_layer.vtp", 2, 1.0, MetricOptions().SagittaRatio, orient == 1);
      AQM_CHECK((pb.CrossField.IsotropicNodes > 0) == (orient == 1), "the cylinder's report");
      // Without the repair of the lattice's defects, which repairs more where the grains meet
      // (with it: 2.2% of irregular vertices with the cross field, 2.6% without).
      QuadMesherSettings settings;
      settings.RepairDefects = false;
      const QuadMesh mesh = MeshQuads(*pb.Dom, *pb.Field, settings);
      const MeshValidity v = CheckMesh(mesh.Mesh, pb.Dom.get(), 30.0);
      AQM_CHECK(v.Valid(), "cylinder (orient " << orient << "): " << v.Describe());
      const MeshQuality q = ComputeMeshQuality(mesh.Mesh, *pb.Field);
      share[orient] = RadialShare(mesh.Mesh, pb, 1.3);
      irregular[orient] = q.IrregularVertices;
      AQM_CHECK(q.IsotropicEdges > 0.1, "the far field's edges have no axes: " << q.IsotropicEdges);
      std::cout << "cylinder, orient " << orient << ": far-field edges within 10 deg of radial "
                << share[orient] << ", irregular " << q.IrregularVertices << ", alignment "
                << q.AlignmentMedian << " / " << q.AlignmentP90 << "\n";
    }
    AQM_CHECK(share[1] > 0.8 && share[0] < 0.7,
      "far field radial: " << share[1] << " with the cross field, " << share[0] << " without");
    AQM_CHECK(irregular[1] < 0.8 * irregular[0],
      "irregular vertices " << irregular[1] << " with, " << irregular[0] << " without");

    // The filter's property and its report.
    vtkSmartPointer<vtkPolyData> input = aqmtest::ReadCase(argv[1], "cylinder_layer.vtp");
    for (int on = 0; on < 2; ++on)
    {
      vtkNew<vtkAnisotropicQuadMesher> mesher;
      mesher->SetInputData(input);
      mesher->SetMetricMode(vtkAnisotropicQuadMesher::TENSOR);
      mesher->SetTensorArray("Metric");
      mesher->SetOrientIsotropicRegions(on == 1);
      mesher->Update();
      auto* json = vtkStringArray::SafeDownCast(
        mesher->GetOutput()->GetFieldData()->GetAbstractArray("CrossField"));
      AQM_CHECK(
        json && (json->GetValue(0).find("\"Iterations\": 0}") == std::string::npos) == (on == 1),
        "field data CrossField (on " << on << "): " << (json ? json->GetValue(0) : "none"));
      AQM_CHECK(mesher->GetOutput()->GetNumberOfCells() > 5000, "the cylinder meshed");
    }
  }
  return aqmtest::Finish("TestCrossField");
}
