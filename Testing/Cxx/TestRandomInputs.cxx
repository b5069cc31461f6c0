// Random inputs, drawn from a seeded generator, through vtkAnisotropicQuadMesher: domains of three
// kinds (star-shaped loops with holes, the metric given at the loop points only; a deformed square
// as a background mesh of quads, a block of it cut out; an annulus between two wavy curves as a
// background mesh) at scales from 1e-3 to 1e3 and offsets up to 1e4, each with a metric field whose
// long side turns across the domain, whose sizes grade by up to 8 and whose aspect ratio runs from
// 1 (isotropic patches, where the cross field orients the lattice) up to 40 (boundary layers along
// a line). Every run must end in a valid all-quad mesh (the mesher's own validity check, written to
// MeshValidity, and every cell a VTK_QUAD) or in a clear error with an empty output; never a crash
// or a hang (ctest's timeout); and since none of these inputs is invalid, every one must mesh
// (seed 40 only after the quad mesher lowered its limit along curved walls). Where the field's long
// side turns by less than 0.2 radians over one cell (Field::Turn; more, and rows of rectangles that
// long cannot follow it) and its longest cell is at most half the domain's diameter (longer, and
// no quad of that shape fits in it), the quality must stay within loose bounds that only a gross
// failure misses. The filter's own measure of the turn (the "MetricTurn" report) must warn exactly
// when the report says so, and find no turn where the long side keeps one direction. Measured
// over seeds 1 to 300 (docs/mesh.md, "Random inputs"): every input meshed, 6 of them (all at aspect
// ratios 20 or 40) after the quad mesher lowered its limit along curved walls; with turns below 0.2
// and cells that fit (155 inputs) the share of edges in the metric band was 0.64 or more, the
// metric scaled Jacobian's minimum 0.048 or more, the elements over the metric area in
// [0.91, 1.26]; 82 warned of the metric's turn.
//
//   TestRandomInputs [COUNT [FIRST_SEED [DIR]]]   (defaults 48 and 1; prints one line per input;
//   with DIR, writes each input there as seed_N.vtp, its metric the point array "Metric", for
//   aqmesh)
#include "Core/aqmGmshWriter.h"
#include "aqmTest.h"
#include "aqmVTKInput.h"
#include "vtkAnisotropicQuadMesher.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <map>
#include <random>
#include <sstream>

namespace
{
using aqmtest::Random;

/// A metric field on the unit-sized reference domain (about [-1, 1]^2): the long side at angle
/// Theta0 + K . x + Wave sin(Omega x), the short size H exp(Grade . x), the aspect ratio either
/// MaxAspect throughout, fading from it to 1 across the domain, or a layer along a line (MaxAspect
/// at the line, 1 beyond Width from it, the short size smallest at the line).
struct Field
{
  double Theta0, Kx, Ky, Wave, Omega, H, Gx, Gy, MaxAspect;
  int Kind; // 0 constant aspect, 1 fading, 2 layer
  double LineAngle, LineOffset, Width;

  static Field Draw(Random& r)
  {
    Field f;
    f.Theta0 = r.Uniform(0.0, M_PI);
    f.Kx = r.Uniform(-1.0, 1.0);
    f.Ky = r.Uniform(-1.0, 1.0);
    f.Wave = r.Uniform(0.0, 0.4);
    f.Omega = r.Uniform(1.0, 4.0);
    f.H = 1.0; // scaled to the wanted element count later
    const double grade = std::log(r.Uniform(1.0, 8.0)) / 2.0, angle = r.Uniform(0.0, 2.0 * M_PI);
    f.Gx = grade * std::cos(angle);
    f.Gy = grade * std::sin(angle);
    const double aspects[] = { 1.0, 2.0, 4.0, 10.0, 20.0, 40.0 };
    f.MaxAspect = aspects[r.Integer(0, 5)];
    f.Kind = r.Integer(0, 2);
    f.LineAngle = r.Uniform(0.0, M_PI);
    f.LineOffset = r.Uniform(-0.5, 0.5);
    f.Width = r.Uniform(0.2, 0.8);
    return f;
  }

  /// (short size, aspect ratio, angle of the long side) at x, y.
  void At(double x, double y, double& h, double& aspect, double& theta) const
  {
    theta = this->Theta0 + this->Kx * x + this->Ky * y + this->Wave * std::sin(this->Omega * x);
    h = this->H * std::exp(this->Gx * x + this->Gy * y);
    aspect = this->MaxAspect;
    if (this->Kind == 1)
    {
      aspect = 1.0 + (this->MaxAspect - 1.0) * 0.5 * (1.0 + std::tanh(2.0 * x));
    }
    else if (this->Kind == 2)
    {
      const double c = std::cos(this->LineAngle), s = std::sin(this->LineAngle);
      const double d = std::abs(-s * x + c * y - this->LineOffset) / this->Width;
      const double t = std::min(1.0, d);
      aspect = 1.0 + (this->MaxAspect - 1.0) * (1.0 - t) * (1.0 - t);
      h *= 1.0 + 3.0 * t;      // smallest at the line
      theta = this->LineAngle; // the long side along the line
    }
  }

  /// The metric tensor (row-major 3x3; the xy block holds M) at x, y.
  void Tensor(double x, double y, double t[9]) const
  {
    double h, a, theta;
    this->At(x, y, h, a, theta);
    // Written out rather than aqm::Compose + aqm::MetricToTensor9: those round differently in
    // the last bits, which moves the meshes of these inputs (150 of the 300 differ) and so the
    // figures docs/mesh.md gives for them.
    const double c = std::cos(theta), s = std::sin(theta);
    const double l1 = 1.0 / (a * h * a * h), l2 = 1.0 / (h * h); // along e1 = (c, s), e2
    const double xx = l1 * c * c + l2 * s * s, xy = (l1 - l2) * c * s, yy = l1 * s * s + l2 * c * c;
    const double v[9] = { xx, xy, 0.0, xy, yy, 0.0, 0.0, 0.0, l2 };
    std::copy(v, v + 9, t);
  }

  /// The largest turn of the long side over one cell's length (radians: h1 |grad theta|) where
  /// the aspect ratio is 2 or more. Above about 0.2 the field asks for rectangles it cannot have:
  /// rows of cells that long must bend (see the top of this file).
  double Turn(const std::vector<std::array<double, 3>>& samples) const
  {
    double turn = 0.0;
    for (const auto& s : samples)
    {
      double h, a, theta;
      this->At(s[0], s[1], h, a, theta);
      if (a >= 2.0 && this->Kind != 2)
      {
        const double gx = this->Kx + this->Wave * this->Omega * std::cos(this->Omega * s[0]);
        turn = std::max(turn, a * h * std::hypot(gx, this->Ky));
      }
    }
    return turn;
  }

  /// The longest cell (the largest h1) at the points given.
  double LongestCell(const std::vector<std::array<double, 3>>& samples) const
  {
    double longest = 0.0;
    for (const auto& s : samples)
    {
      double h, a, theta;
      this->At(s[0], s[1], h, a, theta);
      longest = std::max(longest, a * h);
    }
    return longest;
  }

  /// Integral of 1 / (h1 h2) over the points given with their areas (the element count asked for).
  double Count(const std::vector<std::array<double, 3>>& samples) const
  {
    double n = 0.0;
    for (const auto& s : samples)
    {
      double h, a, theta;
      this->At(s[0], s[1], h, a, theta);
      n += s[2] / (a * h * h);
    }
    return n;
  }
};

/// A generated input in reference coordinates, before scaling: points, polygons (a background mesh)
/// or closed lines (loops), and area samples for sizing.
struct Shape
{
  std::string Name;
  std::vector<std::array<double, 3>> Points;
  std::vector<std::vector<vtkIdType>> Polys, Lines;
  std::vector<std::array<double, 3>> Samples; // x, y, area
};

double Wavy(const std::vector<std::array<double, 3>>& harmonics, double t)
{
  double r = 1.0;
  for (const auto& k : harmonics)
  {
    r += k[1] * std::cos(k[0] * t + k[2]);
  }
  return r;
}

/// Smallest and largest radius of a wavy closed curve (sampled at 720 angles).
std::pair<double, double> RadiusRange(const std::vector<std::array<double, 3>>& harmonics)
{
  double lo = 1e300, hi = 0.0;
  for (int i = 0; i < 720; ++i)
  {
    const double r = Wavy(harmonics, 2.0 * M_PI * i / 720);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  return { lo, hi };
}

std::vector<std::array<double, 3>> Harmonics(Random& r, double amplitude)
{
  std::vector<std::array<double, 3>> h;
  const int n = r.Integer(0, 3);
  for (int i = 0; i < n; ++i)
  {
    const double k = r.Integer(2, 6);
    h.push_back({ k, r.Uniform(0.0, amplitude) / k, r.Uniform(0.0, 2.0 * M_PI) });
  }
  return h;
}

/// Star-shaped outer loop (3 to 80 vertices) with up to three holes (polygons of 3 to 40
/// vertices), loops only. Holes may come close to each other and to the outer loop.
Shape StarWithHoles(Random& r)
{
  Shape s;
  s.Name = "star loops";
  const auto outer = Harmonics(r, 0.5);
  const int n = r.Integer(3, 80);
  std::vector<vtkIdType> ids;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2.0 * M_PI * i / n, rad = Wavy(outer, t);
    ids.push_back(static_cast<vtkIdType>(s.Points.size()));
    s.Points.push_back({ rad * std::cos(t), rad * std::sin(t), 0.0 });
  }
  ids.push_back(ids.front());
  s.Lines.push_back(ids);
  // The outer loop's smallest radius bounds where holes can go.
  const double inner = RadiusRange(outer).first * std::cos(M_PI / n); // the polygon's chords
  std::vector<std::array<double, 3>> holes;                           // centre, radius
  const int nh = r.Integer(0, 3);
  for (int tries = 0; tries < 50 && static_cast<int>(holes.size()) < nh; ++tries)
  {
    const double rad = r.Uniform(0.03, 0.3) * inner, d = r.Uniform(0.0, inner - rad * 1.05),
                 a = r.Uniform(0.0, 2.0 * M_PI);
    const std::array<double, 3> h{ d * std::cos(a), d * std::sin(a), rad };
    bool clear = true;
    for (const auto& o : holes)
    {
      clear = clear && std::hypot(h[0] - o[0], h[1] - o[1]) > 1.02 * (h[2] + o[2]);
    }
    if (!clear)
    {
      continue;
    }
    holes.push_back(h);
    const int m = r.Integer(3, 40);
    std::vector<vtkIdType> hid;
    for (int i = 0; i < m; ++i)
    {
      const double t = 2.0 * M_PI * i / m;
      hid.push_back(static_cast<vtkIdType>(s.Points.size()));
      s.Points.push_back({ h[0] + h[2] * std::cos(t), h[1] + h[2] * std::sin(t), 0.0 });
    }
    hid.push_back(hid.front());
    s.Lines.push_back(hid);
  }
  for (int j = 0; j < 60; ++j)
  {
    for (int i = 0; i < 60; ++i)
    {
      const double x = -2.0 + 4.0 * (i + 0.5) / 60, y = -2.0 + 4.0 * (j + 0.5) / 60;
      const double t = std::atan2(y, x);
      bool in = std::hypot(x, y) < Wavy(outer, t);
      for (const auto& h : holes)
      {
        in = in && std::hypot(x - h[0], y - h[1]) > h[2];
      }
      if (in)
      {
        s.Samples.push_back({ x, y, (4.0 / 60) * (4.0 / 60) });
      }
    }
  }
  return s;
}

/// Adds the quads of a structured (nu + 1) x (nv + 1) block of points numbered from `first`, row
/// by row, skipping those for which `skip(i, j)` holds; records their areas as samples.
void AddGridQuads(
  Shape& s, int first, int nu, int nv, bool periodicU, const std::function<bool(int, int)>& skip)
{
  const int rowLength = periodicU ? nu : nu + 1;
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      if (skip(i, j))
      {
        continue;
      }
      const int i1 = periodicU ? (i + 1) % nu : i + 1;
      const vtkIdType a = first + j * rowLength + i, b = first + j * rowLength + i1,
                      c = first + (j + 1) * rowLength + i1, d = first + (j + 1) * rowLength + i;
      s.Polys.push_back({ a, b, c, d });
      const auto &pa = s.Points[a], &pb = s.Points[b], &pc = s.Points[c], &pd = s.Points[d];
      const double area =
        0.5 * ((pc[0] - pa[0]) * (pd[1] - pb[1]) - (pd[0] - pb[0]) * (pc[1] - pa[1]));
      s.Samples.push_back({ 0.25 * (pa[0] + pb[0] + pc[0] + pd[0]),
        0.25 * (pa[1] + pb[1] + pc[1] + pd[1]), std::abs(area) });
    }
  }
}

/// The square [-1, 1]^2 deformed by a smooth displacement (folding nowhere; its sides bend), as a
/// background mesh
/// of n x n quads, a rectangular block of them cut out (a hole with four corners) half the time.
Shape DeformedSquare(Random& r)
{
  Shape s;
  s.Name = "deformed square";
  const int n = r.Integer(8, 30);
  const double ax = r.Uniform(0.0, 0.12), ay = r.Uniform(0.0, 0.12), kx = r.Integer(1, 2),
               ky = r.Integer(1, 2);
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double u = -1.0 + 2.0 * i / n, v = -1.0 + 2.0 * j / n;
      s.Points.push_back({ u + ax * std::sin(kx * M_PI * v) * (1.0 - 0.5 * u * u),
        v + ay * std::sin(ky * M_PI * u) * (1.0 - 0.5 * v * v), 0.0 });
    }
  }
  int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
  if (r.Uniform(0.0, 1.0) < 0.5)
  {
    i0 = r.Integer(2, n / 2);
    i1 = r.Integer(i0 + 1, n - 3);
    j0 = r.Integer(2, n / 2);
    j1 = r.Integer(j0 + 1, n - 3);
    s.Name += " with a hole";
  }
  AddGridQuads(
    s, 0, n, n, false, [&](int i, int j) { return i >= i0 && i <= i1 && j >= j0 && j <= j1; });
  return s;
}

/// An annulus between two wavy closed curves, as a background mesh of quads (nu around, nv
/// across).
Shape WavyAnnulus(Random& r)
{
  Shape s;
  s.Name = "wavy annulus";
  const auto outer = Harmonics(r, 0.3), inner = Harmonics(r, 0.3);
  // The inner curve inside the outer one everywhere, at least a tenth of the outer's size off it.
  const double ri = r.Uniform(0.15, 0.9) * RadiusRange(outer).first / RadiusRange(inner).second;
  const int nu = r.Integer(24, 96), nv = r.Integer(3, 12);
  for (int j = 0; j <= nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double t = 2.0 * M_PI * i / nu, w = static_cast<double>(j) / nv;
      const double rad = (1.0 - w) * ri * Wavy(inner, t) + w * Wavy(outer, t);
      s.Points.push_back({ rad * std::cos(t), rad * std::sin(t), 0.0 });
    }
  }
  AddGridQuads(s, 0, nu, nv, true, [](int, int) { return false; });
  return s;
}

using aqmtest::FieldString;
using aqmtest::JsonNumber;

struct Tally
{
  int Meshed = 0, Errors = 0;
  int Poor = 0, Warned = 0, PoorWarned = 0; ///< poor: band < 0.85 or metric SJ min < 0.15
};

/// The mesh's int point array `name` (a failed check without one) and its boundary loops as
/// vtkGmshMeshWriter finds them (aqm::FindBoundaryLoops on the cells as the writer reads them; a
/// failed check if that throws); nullptr when either fails.
vtkIntArray* LabelsAndLoops(vtkUnstructuredGrid* mesh, const char* name, const std::string& what,
  std::vector<aqm::BoundaryLoop>& loops)
{
  auto* labels = vtkIntArray::SafeDownCast(mesh->GetPointData()->GetArray(name));
  AQM_CHECK(labels && labels->GetNumberOfValues() == mesh->GetNumberOfPoints(),
    what << ": a " << name << " point array");
  if (!labels)
  {
    return nullptr;
  }
  try
  {
    loops = aqm::FindBoundaryLoops(aqm::ToPlanarCellMesh(mesh));
  }
  catch (const std::exception& e)
  {
    AQM_CHECK(false, what << ": the mesh's boundary loops: " << e.what());
    return nullptr;
  }
  return labels;
}

/// The mesh's "BoundaryLoop" point array is the loop numbering of vtkGmshMeshWriter's groups
/// "boundary_k" (aqm::FindBoundaryLoops on the cells as the writer reads them): k on every point of
/// the k-th loop by decreasing |area|, 0 elsewhere.
void CheckBoundaryLoops(vtkUnstructuredGrid* mesh, const std::string& what)
{
  std::vector<aqm::BoundaryLoop> loops;
  vtkIntArray* labels = LabelsAndLoops(mesh, "BoundaryLoop", what, loops);
  if (!labels)
  {
    return;
  }
  std::vector<int> expected(static_cast<size_t>(mesh->GetNumberOfPoints()), 0);
  for (size_t k = 0; k < loops.size(); ++k)
  {
    for (const int p : loops[k].Nodes)
    {
      expected[p] = static_cast<int>(k + 1);
    }
  }
  int wrong = 0;
  for (vtkIdType p = 0; p < labels->GetNumberOfValues(); ++p)
  {
    wrong += labels->GetValue(p) != expected[p];
  }
  AQM_CHECK(wrong == 0 && !loops.empty(),
    what << ": BoundaryLoop differs from the loops by decreasing area at " << wrong << " points");
}

/// The input's corners: the vertices of its boundary (the edges of one polygon, or the lines)
/// that turn by more than `angle` degrees; in `borderline`, those that turn by `angle` to within
/// 1e-6 degrees (a regular 12-gon's at 30: the mesher, on its scaled coordinates, may count them
/// either way).
std::vector<std::array<double, 2>> InputCorners(
  vtkPolyData* input, double angle, std::vector<std::array<double, 2>>& borderline)
{
  std::map<vtkIdType, std::vector<vtkIdType>> neighbours;
  for (const auto& e : aqmtest::BoundarySegments(input))
  {
    neighbours[e.first].push_back(e.second);
    neighbours[e.second].push_back(e.first);
  }
  std::vector<std::array<double, 2>> corners;
  for (const auto& [p, ab] : neighbours)
  {
    double a[3], b[3], c[3];
    input->GetPoint(ab[0], a);
    input->GetPoint(p, b);
    input->GetPoint(ab[1], c);
    const double u[2] = { b[0] - a[0], b[1] - a[1] }, v[2] = { c[0] - b[0], c[1] - b[1] };
    const double turn =
      std::acos(std::max(-1.0,
        std::min(
          1.0, (u[0] * v[0] + u[1] * v[1]) / (std::hypot(u[0], u[1]) * std::hypot(v[0], v[1]))))) *
      180.0 / M_PI;
    if (std::abs(turn - angle) <= 1e-6)
    {
      borderline.push_back({ b[0], b[1] });
    }
    else if (turn > angle)
    {
      corners.push_back({ b[0], b[1] });
    }
  }
  return corners;
}

/// The mesh's "BoundaryCurve" point array: 0 inside; along each loop, a new curve exactly at the
/// input's corners (a loop without corners, or with one, one curve); each curve one run; numbered
/// 1, 2, ... without gaps, loop after loop (the loops by decreasing |area|), each loop's first
/// curve from its lowest corner (smallest y, then x).
void CheckBoundaryCurves(
  vtkUnstructuredGrid* mesh, vtkPolyData* input, double angle, const std::string& what)
{
  std::vector<aqm::BoundaryLoop> loops;
  vtkIntArray* curves = LabelsAndLoops(mesh, "BoundaryCurve", what, loops);
  if (!curves)
  {
    return;
  }
  std::vector<std::array<double, 2>> borderline;
  const auto corners = InputCorners(input, angle, borderline);
  double bounds[6];
  input->GetBounds(bounds);
  const double tol = 1e-9 * std::hypot(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  std::vector<char> onBoundary(static_cast<size_t>(mesh->GetNumberOfPoints()), 0);
  std::map<int, int> runs;
  int wrongStarts = 0, cornersSeen = 0, wrongFirst = 0, wrongOrder = 0, previous = 0;
  for (const auto& loop : loops)
  {
    const size_t n = loop.Nodes.size();
    std::vector<size_t> atCorner, starts, clearStarts;
    for (size_t i = 0; i < n; ++i)
    {
      const int p = loop.Nodes[i];
      onBoundary[p] = 1;
      double x[3];
      mesh->GetPoint(p, x);
      auto at = [&](const std::vector<std::array<double, 2>>& points)
      {
        return std::any_of(points.begin(), points.end(),
          [&](const std::array<double, 2>& c)
          { return std::hypot(x[0] - c[0], x[1] - c[1]) <= tol; });
      };
      if (at(corners))
      {
        atCorner.push_back(i);
      }
      if (curves->GetValue(p) != curves->GetValue(loop.Nodes[(i + n - 1) % n]))
      {
        starts.push_back(i);
        ++runs[curves->GetValue(p)];
        if (!at(borderline))
        {
          clearStarts.push_back(i);
        }
      }
    }
    cornersSeen += static_cast<int>(atCorner.size());
    // A new curve at each corner and nowhere else (a borderline vertex either way); a loop with
    // one corner is one curve.
    wrongStarts += clearStarts != atCorner && !(atCorner.size() == 1 && starts.empty());
    if (starts.empty())
    {
      ++runs[curves->GetValue(loop.Nodes[0])];
    }
    // The loop's curves follow the previous loop's, the first from its lowest corner.
    int first = 1 << 30;
    for (size_t i = 0; i < n; ++i)
    {
      first = std::min(first, curves->GetValue(loop.Nodes[i]));
    }
    size_t firstAt = 0;
    for (const size_t i : starts)
    {
      firstAt = curves->GetValue(loop.Nodes[i]) == first ? i : firstAt;
    }
    wrongOrder += first != previous + 1;
    previous = first + std::max(0, static_cast<int>(starts.size()) - 1);
    if (!atCorner.empty())
    {
      auto lower = [&](size_t a, size_t b)
      {
        double pa[3], pb[3];
        mesh->GetPoint(loop.Nodes[a], pa);
        mesh->GetPoint(loop.Nodes[b], pb);
        return pa[1] < pb[1] || (pa[1] == pb[1] && pa[0] < pb[0]);
      };
      const size_t lowest = *std::min_element(atCorner.begin(), atCorner.end(), lower);
      // (With one curve, its first point in the loop's order is the loop's smallest node.)
      wrongFirst += starts.empty() ? 0 : lowest != firstAt;
    }
  }
  int insideNonZero = 0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    insideNonZero += !onBoundary[p] && curves->GetValue(p) != 0;
  }
  int numbered = 0, oneRun = 0;
  for (const auto& [c, r] : runs)
  {
    numbered += c == numbered + 1;
    oneRun += r == 1;
  }
  const int count = static_cast<int>(runs.size());
  AQM_CHECK(wrongStarts == 0 && insideNonZero == 0 && numbered == count && oneRun == count &&
      cornersSeen == static_cast<int>(corners.size()) && wrongFirst == 0 && wrongOrder == 0,
    what << ": BoundaryCurve: " << count << " curves for " << corners.size() << " corners ("
         << cornersSeen << " at nodes), " << wrongStarts << " loops with curve starts off the "
         << "corners, " << insideNonZero << " interior points on a curve, numbered 1.." << numbered
         << ", " << oneRun << " in one piece, " << wrongFirst
         << " loops not starting at their lowest corner, " << wrongOrder
         << " loops not following the previous one");
}

void RunOne(uint64_t seed, const std::string& dumpDir, Tally& tally)
{
  Random r(seed);
  const int kind = r.Integer(0, 2);
  Shape shape = kind == 0 ? StarWithHoles(r) : kind == 1 ? DeformedSquare(r) : WavyAnnulus(r);
  Field field = Field::Draw(r);
  // Sizes for 150 to 3000 quads asked for (the count scales as 1 / H^2).
  const double wanted = std::exp(r.Uniform(std::log(150.0), std::log(3000.0)));
  field.H = std::sqrt(field.Count(shape.Samples) / wanted);
  const double turn = field.Turn(shape.Samples);
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  for (const auto& p : shape.Points)
  {
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  const double longest =
    field.LongestCell(shape.Samples) / std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
  const double scale = std::pow(10.0, r.Integer(-3, 3)), ox = r.Uniform(-1e4, 1e4) * (kind == 0),
               oy = r.Uniform(-1e4, 1e4) * (kind == 0);

  std::vector<std::array<double, 3>> world;
  for (const auto& p : shape.Points)
  {
    world.push_back({ ox + scale * p[0], oy + scale * p[1], 0.0 });
  }
  vtkSmartPointer<vtkPolyData> input = aqmtest::MakePolyData(world, shape.Polys, shape.Lines);
  vtkNew<vtkDoubleArray> metric;
  metric->SetName("Metric");
  metric->SetNumberOfComponents(9);
  metric->SetNumberOfTuples(static_cast<vtkIdType>(shape.Points.size()));
  for (size_t i = 0; i < shape.Points.size(); ++i)
  {
    double t[9];
    field.Tensor(shape.Points[i][0], shape.Points[i][1], t);
    for (double& v : t)
    {
      v /= scale * scale;
    }
    metric->SetTuple(static_cast<vtkIdType>(i), t);
  }
  input->GetPointData()->AddArray(metric);
  if (!dumpDir.empty())
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(input);
    w->SetFileName((dumpDir + "/seed_" + std::to_string(seed) + ".vtp").c_str());
    w->Write();
  }

  vtkNew<vtkAnisotropicQuadMesher> mesher;
  aqmtest::ErrorCapture errors(mesher);
  mesher->SetInputData(input);
  mesher->SetMetricMode(vtkAnisotropicQuadMesher::TENSOR);
  mesher->SetTensorArray("Metric");
  mesher->SetSeed(static_cast<int>(seed % 1000));
  const auto t0 = std::chrono::steady_clock::now();
  mesher->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  std::ostringstream what;
  what << "seed " << seed << ": " << shape.Name << " (" << shape.Points.size()
       << " points), aspect " << field.MaxAspect << " kind " << field.Kind << ", scale " << scale
       << ", " << static_cast<int>(wanted) << " quads asked, turn " << turn << ", longest cell "
       << longest;
  std::cout << what.str();
  if (errors.Count > errors.Warnings)
  {
    ++tally.Errors;
    std::cout << ": error: " << errors.Text.substr(errors.Text.find("): ") + 3, 400) << "\n";
    AQM_CHECK(mesh->GetNumberOfCells() == 0 && mesher->GetPackedCells()->GetNumberOfPoints() == 0,
      what.str() << ": an error leaves both outputs empty");
    // None of these inputs is invalid (holes inside the outer loop and apart, no crossing).
    AQM_CHECK(false, what.str() << ": every input here meshes");
    return;
  }
  ++tally.Meshed;
  const std::string validity = FieldString(mesh, "MeshValidity"),
                    quality = FieldString(mesh, "MeshQuality");
  bool allQuads = mesh->GetNumberOfCells() > 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    allQuads = allQuads && mesh->GetCellType(c) == VTK_QUAD;
  }
  const double sjMin = JsonNumber(quality, "MetricJacobianMin"),
               band = JsonNumber(quality, "EdgesInBand"),
               count = JsonNumber(quality, "ElementsOverMetricArea"),
               median = JsonNumber(quality, "AlignmentMedian");
  const double sagitta = JsonNumber(FieldString(mesh, "CurvatureLimit"), "SagittaRatio");
  const bool lowered = errors.Text.find("folded at the boundary") != std::string::npos;
  AQM_CHECK(lowered ? sagitta < 0.5 : sagitta == 0.5,
    what.str() << ": a warning says the limit along curved walls was lowered, to " << sagitta);
  // The metric's turn, measured by the filter on the user's field: a warning iff the report says
  // so; and none where the long side keeps one direction (a layer along a line).
  const std::string turnReport = FieldString(mesh, "MetricTurn");
  const bool turnWarning = errors.Text.find("over one cell's length") != std::string::npos;
  AQM_CHECK(turnWarning == (turnReport.find("\"Warn\": true") != std::string::npos) &&
      errors.Warnings == lowered + turnWarning,
    what.str() << ": the warnings " << errors.Text << " and the report " << turnReport);
  AQM_CHECK(field.Kind != 2 || JsonNumber(turnReport, "Max") < 1e-6,
    what.str() << ": a direction that does not turn, measured " << turnReport);
  const bool poor = JsonNumber(quality, "EdgesInBand") < 0.85 || sjMin < 0.15;
  tally.Poor += poor;
  tally.Warned += turnWarning;
  tally.PoorWarned += poor && turnWarning;
  std::cout << ": " << mesh->GetNumberOfCells() << " quads, " << seconds << " s, in band " << band
            << ", metric SJ min " << sjMin << ", elements / metric area " << count
            << ", alignment median " << median << ", metric turn " << turnReport
            << (lowered ? ", sagitta ratio " + std::to_string(sagitta) : "") << "\n";
  AQM_CHECK(allQuads, what.str() << ": every cell a quad");
  AQM_CHECK(aqmtest::IsValidMesh(validity), what.str() << ": a valid mesh, got " << validity);
  CheckBoundaryLoops(mesh, what.str());
  CheckBoundaryCurves(
    mesh, input, std::min(mesher->GetFeatureAngle(), mesher->GetMaximumBoundaryTurn()), what.str());
  if (turn < 0.2 && longest <= 0.5)
  {
    AQM_CHECK(sjMin >= 0.03 && band >= 0.6 && count >= 0.85 && count <= 1.3,
      what.str() << ": quality far off: " << quality);
  }
}
}

int main(int argc, char* argv[])
{
  const int count = argc > 1 ? std::atoi(argv[1]) : 48;
  const uint64_t first = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  Tally tally;
  for (int i = 0; i < count; ++i)
  {
    RunOne(first + static_cast<uint64_t>(i), argc > 3 ? argv[3] : "", tally);
  }
  std::cout << tally.Meshed << " meshed, " << tally.Errors << " errors; " << tally.Poor
            << " poor (in band < 0.85 or metric SJ min < 0.15), " << tally.Warned
            << " warned of the metric's turn, " << tally.PoorWarned << " of them poor\n";
  return aqmtest::Finish("TestRandomInputs");
}
