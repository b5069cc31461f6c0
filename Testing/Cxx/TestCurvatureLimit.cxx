// The metric's limit along curved walls (aqmCurvatureLimit.h): the limit's value on smooth and
// coarsely drawn walls, its growth away from them, where it does not apply, and what it is for (the
// cylinder's wall-resolved layer folds without it).
#include "Core/aqmCurvatureLimit.h"
#include "Core/aqmMeshCheck.h"
#include "Core/aqmMeshQuality.h"
#include "Core/aqmQuadMesher.h"
#include "aqmBundledCases.h"
#include "aqmTest.h"

#include "vtkAnisotropicQuadMesher.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <string>

using namespace aqm;

namespace
{
Loop Circle(double r, int n, bool ccw)
{
  Loop l;
  for (int k = 0; k < n; ++k)
  {
    const double a = (ccw ? 1 : -1) * 2 * M_PI * k / n;
    l.push_back({ r * std::cos(a), r * std::sin(a) });
  }
  return l;
}

const Loop Square{ { -4, -4 }, { 4, -4 }, { 4, 4 }, { -4, 4 } };

/// A wall-resolved layer around the origin: size Normal(r) along the radius, Along(r) across it.
class RadialField : public MetricField
{
public:
  static double Normal(double r) { return 1e-3 + 0.1 * std::max(0.0, r - 0.5); }
  static double Along(double r) { return 0.05 + 0.02 * std::max(0.0, r - 0.5); }
  Metric At(Vec2 p) const override
  {
    const double r = Norm(p);
    Frame f;
    f.e2 = (1.0 / r) * p;
    f.e1 = { -f.e2.y, f.e2.x };
    f.h1 = Along(r);
    f.h2 = Normal(r);
    return Compose(f);
  }
};

/// The same layer on the inside of the circle of radius 0.5.
class PipeField : public RadialField
{
public:
  Metric At(Vec2 p) const override
  {
    const double r = Norm(p);
    const Vec2 unit = r > 0.0 ? (1.0 / r) * p : Vec2{ 1.0, 0.0 };
    return RadialField::At((1.0 - std::min(r, 0.5)) * unit); // radius 1 - r: the wall at 0.5
  }
};

/// A layer along the ellipse x^2 / 0.36 + y^2 / 0.16 = 1: size 1e-3 along the ellipse's normal
/// direction (x / 0.36, y / 0.16) and 0.05 across it.
class EllipseField : public MetricField
{
public:
  Metric At(Vec2 p) const override
  {
    const Vec2 g{ p.x / 0.36, p.y / 0.16 };
    Frame f;
    f.e2 = (1.0 / Norm(g)) * g;
    f.e1 = { -f.e2.y, f.e2.x };
    f.h1 = 0.05;
    f.h2 = 1e-3;
    return Compose(f);
  }
};

/// Size of m along the unit vector t.
double SizeAlong(const Metric& m, Vec2 t)
{
  return 1.0 / m.Length(t);
}

/// The boundary cells' spacing along t: a unit apart in the packing's SpacingLength (what the
/// limit bounds; the metric's size along t where t is one of its axes).
double Spacing(const Metric& m, Vec2 t)
{
  return 1.0 / SpacingLength(m, Decompose(m), t);
}

/// A wall-resolved layer inside a pipe: the annulus 0.2 < r < 0.5 as a polar background mesh of
/// 400 sectors, rings one normal size apart, with the tensor array "Metric" of PipeField.
vtkSmartPointer<vtkPolyData> PipeLayer()
{
  std::vector<double> radii{ 0.5 };
  while (radii.back() > 0.2)
  {
    radii.push_back(std::max(0.2, radii.back() - RadialField::Normal(1.0 - radii.back())));
  }
  const int n = 400;
  std::vector<std::array<double, 3>> points;
  for (double r : radii)
  {
    for (int k = 0; k < n; ++k)
    {
      points.push_back({ r * std::cos(2 * M_PI * k / n), r * std::sin(2 * M_PI * k / n), 0.0 });
    }
  }
  std::vector<std::vector<vtkIdType>> quads;
  for (size_t i = 0; i + 1 < radii.size(); ++i)
  {
    for (int k = 0; k < n; ++k)
    {
      const vtkIdType a = static_cast<vtkIdType>(i * n + k),
                      b = static_cast<vtkIdType>(i * n + (k + 1) % n);
      quads.push_back({ a, b, b + n, a + n }); // counter-clockwise: outer ring first
    }
  }
  auto pd = aqmtest::MakePolyData(points, quads, {});
  vtkNew<vtkDoubleArray> tensors;
  tensors->SetName("Metric");
  tensors->SetNumberOfComponents(9);
  const PipeField field;
  for (const auto& x : points)
  {
    const Metric m = field.At({ x[0], x[1] });
    const double t[9] = { m.xx, m.xy, 0, m.xy, m.yy, 0, 0, 0, 1 };
    tensors->InsertNextTuple(t);
  }
  pd->GetPointData()->AddArray(tensors);
  return pd;
}

double Relative(double a, double b)
{
  return std::fabs(a - b) / std::fabs(b);
}

/// The problem's mesh with the default settings: valid, its worst metric scaled Jacobian at least
/// `floor`.
void CheckDefaultMesh(const Problem& pb, double floor, const std::string& what)
{
  const QuadMesh mesh = MeshQuads(*pb.Dom, *pb.Field, QuadMesherSettings());
  const double worst = ComputeMeshQuality(mesh.Mesh, *pb.Field).MetricJacobianMin;
  AQM_CHECK(CheckMesh(mesh.Mesh, pb.Dom.get(), 30.0).Valid() && worst >= floor,
    what << ": valid, metric SJ min " << worst);
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    return 2;
  }
  const CurvatureLimitOptions options; // sagitta ratio 0.5, growth 0.25
  const double ratio = options.SagittaRatio, growth = options.Growth;

  // A finely drawn hole of radius 0.5, stored either way round: the smooth limit sqrt(2 c R h).
  for (bool ccw : { false, true })
  {
    const int n = 400;
    const Domain domain({ Square, Circle(0.5, n, ccw) });
    CurvatureLimitReport report;
    auto field = LimitBoundaryCurvature(
      domain, std::unique_ptr<MetricField>(new RadialField), options, &report);
    const RadialField base;
    const std::string name = ccw ? "hole stored counter-clockwise" : "hole stored clockwise";
    // The discrete curvature of the n-gon: turning 2 pi / n over segments of 2 R sin(pi / n).
    const double radius = 2 * 0.5 * std::sin(M_PI / n) / (2 * M_PI / n);
    const double limit = std::sqrt(2 * ratio * radius * RadialField::Normal(0.5));
    AQM_CHECK(report.LimitedVertices == n,
      name << ": every vertex limited (" << report.LimitedVertices << ")");
    AQM_CHECK(Relative(report.SmallestRatio, limit / RadialField::Along(0.5)) < 1e-9,
      name << ": smallest ratio " << report.SmallestRatio);
    const Loop& hole = domain.GetLoops()[1];
    for (int k : { 0, 57, 311 })
    {
      const Vec2 p = hole[k], normal = (1.0 / Norm(p)) * p, t{ -normal.y, normal.x };
      const Metric m = field->At(p);
      AQM_CHECK(Relative(SizeAlong(m, t), limit) < 1e-9,
        name << ", vertex " << k << ": size along the wall " << SizeAlong(m, t) << ", want "
             << limit);
      AQM_CHECK(Relative(SizeAlong(m, normal), RadialField::Normal(0.5)) < 1e-9,
        name << ", vertex " << k << ": the size along the normal is the metric's");
      // Straight out from the vertex (its nearest boundary point) the limit grows by `growth` per
      // unit distance, up to the metric's size.
      for (double d : { 0.01, 0.04, 0.5 })
      {
        const Vec2 q = (1.0 + d / Norm(p)) * p;
        const double want = std::min(RadialField::Along(0.5 + d), limit + growth * d);
        AQM_CHECK(Relative(SizeAlong(field->At(q), t), want) < 1e-9,
          name << ", vertex " << k << ", distance " << d << ": size along the wall "
               << SizeAlong(field->At(q), t) << ", want " << want);
      }
      // 1.1 from the hole (and 2.4 from the square), beyond the limit's reach: the metric as given.
      const Vec2 far = (1.6 / Norm(p)) * p;
      const Metric a = field->At(far), b = base.At(far);
      AQM_CHECK(a.xx == b.xx && a.xy == b.xy && a.yy == b.yy, name << ": unchanged far away");
    }
  }

  // An elliptic hole (semi-axes 0.6 and 0.4, 300 points): its vertices' limits differ, and between
  // them 1 / L and the wall's direction are interpolated along the segment.
  {
    const int n = 300;
    Loop ellipse;
    for (int k = 0; k < n; ++k)
    {
      const double a = -2 * M_PI * k / n;
      ellipse.push_back({ 0.6 * std::cos(a), 0.4 * std::sin(a) });
    }
    const Domain domain({ Square, ellipse });
    const EllipseField base;
    auto field =
      LimitBoundaryCurvature(domain, std::unique_ptr<MetricField>(new EllipseField), options);
    // The vertex's limit and bisector, written out here as the header states them.
    auto vertex = [&](int k, double& inverse, Vec2& tangent)
    {
      const Vec2 u = ellipse[k] - ellipse[(k + n - 1) % n], v = ellipse[(k + 1) % n] - ellipse[k];
      const double theta = std::acos(Dot(u, v) / (Norm(u) * Norm(v))),
                   l = 0.5 * (Norm(u) + Norm(v));
      tangent = (1.0 / Norm((1.0 / Norm(u)) * u + (1.0 / Norm(v)) * v)) *
        ((1.0 / Norm(u)) * u + (1.0 / Norm(v)) * v);
      const Metric m = base.At(ellipse[k]);
      const double h = SizeAlong(m, { -tangent.y, tangent.x });
      const double kink = 2 * ratio * h / theta;
      const double length = kink <= l ? kink : std::sqrt(2 * ratio * h * l / theta);
      inverse = length < Spacing(m, tangent) ? 1.0 / length : 0.0;
    };
    int checked = 0;
    for (int k : { 3, 70, 150, 222 })
    {
      double qa, qb;
      Vec2 ta, tb;
      vertex(k, qa, ta);
      vertex((k + 1) % n, qb, tb);
      AQM_CHECK(qa > 0.0 && qb > 0.0, "ellipse, segment " << k << ": both ends limited");
      for (double T : { 0.25, 0.5, 0.9 })
      {
        const Vec2 a = ellipse[k], b = ellipse[(k + 1) % n], foot = a + T * (b - a);
        const Vec2 out = (1.0 / Norm(b - a)) * Vec2{ b.y - a.y, a.x - b.x }; // into the domain
        for (double d : { 0.0, 0.003, 0.02 })
        {
          const Vec2 q = foot + d * out;
          const Vec2 t = (1.0 / Norm((1 - T) * ta + T * tb)) * ((1 - T) * ta + T * tb);
          const double limit = 1.0 / ((1 - T) * qa + T * qb) + growth * d;
          const double want = std::min(limit, Spacing(base.At(q), t));
          AQM_CHECK(Relative(Spacing(field->At(q), t), want) < 1e-9,
            "ellipse, segment " << k << ", T " << T << ", distance " << d
                                << ": cells' spacing along the wall " << Spacing(field->At(q), t)
                                << ", want " << want);
          checked += limit < Spacing(base.At(q), t);
        }
      }
    }
    AQM_CHECK(checked > 20, "ellipse: the limit binds at most of the points (" << checked << ")");
  }

  // A wall that bulges out of the domain (a pipe seen from inside) is limited the same way: the
  // quads there do not fold but shear in metric space.
  {
    const Domain domain({ Circle(0.5, 400, true) });
    CurvatureLimitReport report;
    auto field =
      LimitBoundaryCurvature(domain, std::unique_ptr<MetricField>(new PipeField), options, &report);
    const Vec2 p = domain.GetLoops()[0][123], normal = (1.0 / Norm(p)) * p,
               t{ -normal.y, normal.x };
    const double radius = 2 * 0.5 * std::sin(M_PI / 400) / (2 * M_PI / 400);
    const double limit = std::sqrt(2 * ratio * radius * RadialField::Normal(0.5));
    AQM_CHECK(report.LimitedVertices == 400 && Relative(SizeAlong(field->At(p), t), limit) < 1e-9,
      "inside a circle: " << report.LimitedVertices << " vertices limited, size along the wall "
                          << SizeAlong(field->At(p), t) << ", want " << limit);
  }

  // A coarsely drawn hole (a 24-gon, segments longer than the cells): the kink's limit
  // 2 c h / theta at the vertices.
  {
    const Domain domain({ Square, Circle(0.5, 24, false) });
    auto field =
      LimitBoundaryCurvature(domain, std::unique_ptr<MetricField>(new RadialField), options);
    const Vec2 p = domain.GetLoops()[1][5], normal = (1.0 / Norm(p)) * p, t{ -normal.y, normal.x };
    const double limit = 2 * ratio * RadialField::Normal(0.5) / (2 * M_PI / 24);
    AQM_CHECK(Relative(SizeAlong(field->At(p), t), limit) < 1e-9,
      "24-gon: size along the wall " << SizeAlong(field->At(p), t) << ", want " << limit);
  }

  // A sharp corner that the domain wraps around (a wedge-shaped hole, its tip turning the wall by
  // 177 degrees; its sides drawn every 0.01): limited like a coarsely drawn wall, 2 c h / theta at
  // the tip, across the direction from the tip in its fan, and graded along both sides.
  {
    const Vec2 tip{ 1.0, 0.0 };
    // Short side 5e-4 along the sides' normals, along the direction from the tip behind it.
    class TipField : public MetricField
    {
    public:
      Metric At(Vec2 p) const override
      {
        const Vec2 d = p - Vec2{ 1.0, 0.0 };
        Frame f;
        f.e2 = d.x >= 0.0 ? (Norm(d) > 0.0 ? (1.0 / Norm(d)) * d : Vec2{ 1.0, 0.0 })
                          : (1.0 / std::hypot(0.03, 1.0)) * Vec2{ 0.03, p.y >= 0.0 ? 1.0 : -1.0 };
        f.e1 = { -f.e2.y, f.e2.x };
        f.h1 = 0.02;
        f.h2 = 5e-4;
        return Compose(f);
      }
    };
    Loop wedge;
    for (int k = 0; k <= 100; ++k) // clockwise (a hole): lower side out to the tip, upper back
    {
      wedge.push_back({ 0.01 * k, -0.03 * (1.0 - 0.01 * k) });
    }
    for (int k = 99; k > 0; --k)
    {
      wedge.push_back({ 0.01 * k, 0.03 * (1.0 - 0.01 * k) });
    }
    const Domain domain({ { { -1, -1 }, { 3, -1 }, { 3, 1 }, { -1, 1 } }, wedge });
    const double theta = TurningAngle(wedge[100] - wedge[99], wedge[101] - wedge[100]);
    const double kink = 2.0 * 0.5 * 5e-4 / theta;
    CurvatureLimitReport report;
    auto field = LimitBoundaryCurvature(
      domain, std::unique_ptr<MetricField>(new TipField), CurvatureLimitOptions(), &report);
    AQM_CHECK(report.LimitedVertices > 0 && std::fabs(report.SmallestRatio - kink / 0.02) < 1e-9,
      "wedge: the tip is limited (" << report.LimitedVertices << " vertices, smallest ratio "
                                    << report.SmallestRatio << ")");
    const double fan = SizeAlong(field->At(tip + Vec2{ 0.01, 0.0 }), { 0.0, 1.0 });
    AQM_CHECK(Relative(fan, kink + 0.1 * 0.01) < 1e-9,
      "wedge: across its fan 0.01 behind the tip " << fan << ", not " << kink + 0.1 * 0.01);
    const Vec2 side = wedge[105], along = (1.0 / Norm(tip - side)) * (tip - side);
    const double graded = SizeAlong(field->At(side), along);
    AQM_CHECK(Relative(graded, kink + 0.1 * Norm(tip - side)) < 1e-9,
      "wedge: along its side 0.05 from the tip " << graded << ", not "
                                                 << kink + 0.1 * Norm(tip - side));
    const double far = SizeAlong(field->At(wedge[140]), along);
    AQM_CHECK(Relative(far, 0.02) < 1e-9, "wedge: along its side 0.4 from the tip " << far);
  }

  // A right-angled corner that the domain wraps around (an L's, at (1, 1)) is limited only where a
  // layer's cells could not wrap around it (aqmCurvatureLimit.cxx, LayerWraps): cells about as
  // long as high (a uniform metric, aspect ratio 2, its long side at 20 degrees) need no limit,
  // and the field comes back unchanged; the bundled step's top corner, where every wall's layer
  // (aspect ratio 20) fans around it, is limited with its walls (the corner's kink limit 2 c h /
  // theta is 2 / pi of its cells' spacing h there, and grows by 0.1 per unit of distance across
  // the fan); at a quarter of its sizes its mesh is valid and its worst quad 0.60 (0.21 without
  // the limit: docs/limits.md).
  {
    // The L as an outer loop (the domain on its left) and as a hole in a square (its corners the
    // other way round: the domain wraps around five of them).
    const Loop l{ { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } };
    const Loop hole(l.rbegin(), l.rend());
    const Loop around{ { -1, -1 }, { 3, -1 }, { 3, 3 }, { -1, 3 } };
    const double a = 20.0 * M_PI / 180.0;
    for (const std::vector<Loop>& loops :
      { std::vector<Loop>{ l }, std::vector<Loop>{ around, hole } })
    {
      MetricField* base =
        new UniformMetricField(FromDirectionSizeAspect({ -std::sin(a), std::cos(a) }, 0.05, 2.0));
      const Domain domain(loops);
      CurvatureLimitReport report;
      auto field = LimitBoundaryCurvature(
        domain, std::unique_ptr<MetricField>(base), CurvatureLimitOptions(), &report);
      AQM_CHECK(field.get() == base && report.LimitedVertices == 0,
        "an L of cells about as long as high (" << loops.size() << " loops): no limit ("
                                                << report.LimitedVertices << " vertices)");
    }

    const Problem step = aqmcases::Read(argv[1], "step_layers.vtp", 1);
    AQM_CHECK(step.CurvatureLimit.LimitedVertices > 0 &&
        std::fabs(step.CurvatureLimit.SmallestRatio - 2.0 / M_PI) < 1e-6,
      "the step: its top corner limited (" << step.CurvatureLimit.LimitedVertices
                                           << " vertices, smallest ratio "
                                           << step.CurvatureLimit.SmallestRatio << ")");
    // The core's coordinates: the channel [0, 6] x [0, 1] centred on the origin and scaled by s.
    const double s = (step.Dom->GetHi().x - step.Dom->GetLo().x) / 6.0;
    auto core = [&](double x, double y) { return step.Dom->GetLo() + Vec2{ s * x, s * y }; };
    // 0.01 from the corner along its bisector into the domain: across it, the kink limit of the
    // corner's cell height 0.0025 (2 c h / theta) grown by 0.1 per unit of distance.
    const double r = 0.01, expected = s * (2.0 * 0.5 * 0.0025 / (0.5 * M_PI) + 0.1 * r);
    const Vec2 at = core(1.0 + r * M_SQRT1_2, 0.5 + r * M_SQRT1_2);
    const double fan = SizeAlong(step.Field->At(at), { -M_SQRT1_2, M_SQRT1_2 });
    AQM_CHECK(Relative(fan, expected) < 1e-6,
      "the step: across its corner's fan 0.01 from it " << fan / s << ", not " << expected / s);
    // At a quarter of its sizes (97,023 quads, 1.8 s) its worst quad, at that corner, is 0.21
    // without the limit and 0.60 with it (0.26 without in 17.7 s, before the triangulation's
    // flips were made to converge).
    CheckDefaultMesh(
      aqmcases::Read(argv[1], "step_layers.vtp", 1, 0.25), 0.45, "the step at sizes x0.25");
  }
  // The ramp of 45 degrees with the step's layers: its top corner turns by less than a right
  // angle, and is limited where the layer's cells are more than ObliqueWrapFactor (4) times its
  // arc apart (5 to 8 times at sizes x1); at half of them (23,524 quads) its worst quad
  // is 0.51 with the limit, 0.37 without (at the corner).
  {
    const Problem ramp = aqmcases::Read(argv[1], "ramp_layers.vtp", 1, 0.5);
    AQM_CHECK(ramp.CurvatureLimit.LimitedVertices > 0, "the ramp's top corner is limited");
    CheckDefaultMesh(ramp, 0.45, "the ramp at sizes x0.5");
  }

  // Where the limit does not apply, the field comes back unchanged (the same object).
  {
    auto unchanged =
      [&](const std::vector<Loop>& loops, const CurvatureLimitOptions& o, const char* what)
    {
      const Domain domain(loops);
      MetricField* base = new RadialField;
      CurvatureLimitReport report;
      auto field = LimitBoundaryCurvature(domain, std::unique_ptr<MetricField>(base), o, &report);
      AQM_CHECK(field.get() == base && report.LimitedVertices == 0,
        what << ": no limit (" << report.LimitedVertices << " vertices)");
    };
    // The inside of a circle of radius 0.6, where the field's cells are short enough for the wall
    // (at r = 0.6: 0.052 along it, the limit sqrt(2 c R h) = 0.081).
    unchanged({ Circle(0.6, 400, true) }, options, "the inside of a circle of radius 0.6");
    // A square hole: its vertices are corners (nodes of the mesh) that turn by 90 degrees, not
    // sharp ones; its sides straight.
    unchanged({ Square, { { -0.5, -0.5 }, { -0.5, 0.5 }, { 0.5, 0.5 }, { 0.5, -0.5 } } }, options,
      "a square hole");
    CurvatureLimitOptions off;
    off.SagittaRatio = 0.0;
    unchanged({ Square, Circle(0.5, 400, false) }, off, "sagitta ratio 0");
    // A hole so large for the cells that they already follow it.
    CurvatureLimitOptions loose;
    loose.SagittaRatio = 100.0;
    unchanged({ Square, Circle(0.5, 400, false) }, loose, "sagitta ratio 100");
  }

  // What the limit is for: the bundled cylinder (aspect ratio 50 at a wall of radius 0.5) folds
  // without it and meets the quality targets but the alignment's with it (TestQuadMesher).
  {
    aqm::MetricOptions mo = aqmcases::Options(2);
    mo.SagittaRatio = 0.0;
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((std::string(argv[1]) + "/cylinder_layer.vtp").c_str());
    reader->Update();
    const Problem without = ReadProblem(reader->GetOutput(), mo);
    const QuadMesh folded = MeshQuads(*without.Dom, *without.Field, QuadMesherSettings());
    const MeshValidity v = CheckMesh(folded.Mesh, without.Dom.get(), 30.0);
    std::cout << "cylinder without the limit: " << v.NotConvex << " not convex, "
              << v.NotConvexAtBoundary << " at the boundary\n";
    AQM_CHECK(v.NotConvex > 0 && v.NotConvexAtBoundary * 2 >= v.NotConvex,
      "the cylinder without the limit: quads folded at the wall (" << v.Describe() << ")");
    const Problem with = aqmcases::Read(argv[1], "cylinder_layer.vtp", 2);
    AQM_CHECK(with.CurvatureLimit.LimitedVertices == 200,
      "the cylinder: every wall vertex limited (" << with.CurvatureLimit.LimitedVertices << ")");
    const QuadMesh mesh = MeshQuads(*with.Dom, *with.Field, QuadMesherSettings());
    const MeshValidity w = CheckMesh(mesh.Mesh, with.Dom.get(), 30.0);
    AQM_CHECK(w.Valid(), "the cylinder with the limit: " << w.Describe());
  }
  // Inside a pipe (radius 0.5, aspect ratio 50 at the wall) the quads do not fold without the
  // limit, but shear: measured 0.943 of the edges in the metric band and a metric scaled
  // Jacobian mean of 0.948 without it, 0.973 and 0.975 with it (0.863 and 0.880 without it
  // before the global alignment solve held escalated edges near their start lengths). Valid both
  // ways; the limit must gain clearly.
  {
    auto pipe = PipeLayer();
    double band[2], mean[2];
    for (double sagitta : { 0.5, 0.0 })
    {
      aqm::MetricOptions mo = aqmcases::Options(1);
      mo.SagittaRatio = sagitta;
      const Problem pb = ReadProblem(pipe, mo);
      const QuadMesh mesh = MeshQuads(*pb.Dom, *pb.Field, QuadMesherSettings());
      const MeshValidity v = CheckMesh(mesh.Mesh, pb.Dom.get(), 30.0);
      const MeshQuality q = ComputeMeshQuality(mesh.Mesh, *pb.Field);
      const std::string name = sagitta > 0 ? "the pipe with the limit" : "the pipe without it";
      std::cout << name << ": " << q.ToJson() << "\n";
      AQM_CHECK(v.Valid(), name << ": " << v.Describe());
      band[sagitta > 0] = q.EdgesInBand;
      mean[sagitta > 0] = q.MetricJacobianMean;
    }
    AQM_CHECK(band[1] >= 0.95 && band[1] > band[0] + 0.02 && mean[1] > mean[0] + 0.015,
      "the pipe: in band " << band[1] << " with the limit, " << band[0]
                           << " without; metric SJ mean " << mean[1] << " and " << mean[0]);
  }

  // The filter's property reaches the core: by default the cylinder meshes and its field data
  // says how the metric was limited; with the ratio 0 the mesh folds, an error and an empty output.
  {
    vtkNew<vtkAnisotropicQuadMesher> mesher;
    AQM_CHECK(mesher->GetBoundarySagittaRatio() == aqm::MetricOptions().SagittaRatio,
      "the filter's default sagitta ratio is the core's");
    mesher->SetInputData(aqmtest::ReadCase(argv[1], "cylinder_layer.vtp"));
    mesher->SetMetricMode(vtkAnisotropicQuadMesher::DIRECTION_SIZE_ASPECT);
    mesher->SetDirectionArray("X2");
    mesher->SetSizeArray("BaseSize");
    mesher->SetAspectRatioArray("AspectRatio");
    mesher->Update();
    vtkUnstructuredGrid* mesh = mesher->GetOutput();
    auto* limit =
      vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("CurvatureLimit"));
    AQM_CHECK(mesh->GetNumberOfCells() > 0 && limit &&
        limit->GetValue(0).find("\"LimitedVertices\": 200,") != std::string::npos,
      "the filter meshes the cylinder and reports the limit ("
        << (limit ? limit->GetValue(0) : std::string("no CurvatureLimit")) << ")");
    mesher->SetBoundarySagittaRatio(0.0);
    std::cout << "an error about the folded mesh is expected:\n";
    mesher->Update();
    AQM_CHECK(mesher->GetOutput()->GetNumberOfCells() == 0,
      "without the limit the filter's output is empty (the mesh folds)");
  }
  return aqmtest::Finish("TestCurvatureLimit");
}
