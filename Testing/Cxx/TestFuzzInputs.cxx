// Mutated inputs (a seeded fuzzer) through vtkAnisotropicQuadMesher: the bundled cases of every
// input kind (background meshes of triangles and of quads, closed loops with and without vertex
// cells), each with one to three random mutations of the kinds a user's data or a broken exporter
// produce: points moved (a little, so that loops cross or cells fold, or far, a spike), points
// made to coincide, pushed off the plane, or given a NaN; loop points repeated, a loop or a cell
// reversed, cells removed or duplicated, a stray cell added across the domain, an open polyline or
// a vertex outside; metric tensors made NaN, negative, non-symmetric, huge, tiny or extremely
// anisotropic at a point, or scaled everywhere; a direction vector scaled by 1e-300 to 1e300, zero,
// NaN or along z, a size or an aspect ratio zero, negative, NaN, infinite or extreme; and, on a
// third of the runs instead and on a third besides, one to four of the mesher's properties set at
// random within their ranges (output mode, merge score, augmenting depth, valence cost, sweeps,
// smoothing, boundary sliding, length repair, global alignment, size scale, feature angle, boundary
// turn, sagitta ratio, cross field, scattered interpolation, seed, iterations, initial
// configuration, the metric as direction/size/aspect arrays or uniform). Each run must end either
// in a valid mesh of the mode's cells (the mesher's validity check: strictly convex
// counter-clockwise cells, conformity, boundary on the input, corners, area) or in an error with a
// message and both outputs empty; never a crash or a hang (ctest's timeout), never a mesh that
// fails its check; and a bundled input left as it is must mesh with any options (or ask for more
// nodes than the limit).
//
//   TestFuzzInputs DATA_DIR [COUNT [FIRST_SEED]]   (defaults 96 and 1; one line per run)
#include "aqmTest.h"
#include "vtkAnisotropicQuadMesher.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace
{
using aqmtest::Random;

/// The input's cells as id lists, by kind, to mutate and rebuild.
struct Cells
{
  std::vector<std::vector<vtkIdType>> Verts, Lines, Polys;

  explicit Cells(vtkPolyData* pd)
  {
    auto read = [](vtkCellArray* a, std::vector<std::vector<vtkIdType>>& out)
    {
      vtkNew<vtkIdList> ids;
      for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
      {
        a->GetCellAtId(c, ids);
        out.emplace_back(ids->begin(), ids->end());
      }
    };
    read(pd->GetVerts(), this->Verts);
    read(pd->GetLines(), this->Lines);
    read(pd->GetPolys(), this->Polys);
  }

  void Write(vtkPolyData* pd) const
  {
    auto write = [](const std::vector<std::vector<vtkIdType>>& in)
    {
      vtkNew<vtkCellArray> a;
      for (const auto& c : in)
      {
        a->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
      }
      return a;
    };
    pd->SetVerts(write(this->Verts));
    pd->SetLines(write(this->Lines));
    pd->SetPolys(write(this->Polys));
  }
};

/// One random mutation of pd (its points, cells or "Metric" array); returns what it did, and
/// clears `harmless` unless it leaves a valid input valid (a cell or loop reversed, a loop point
/// repeated, a vertex added outside, a point moved onto itself, the metric times 1).
std::string Mutate(vtkPolyData* pd, Cells& cells, Random& r, bool& harmless)
{
  bool keep = false; // this mutation is harmless
  vtkPoints* pts = pd->GetPoints();
  vtkDataArray* metric = pd->GetPointData()->GetArray("Metric");
  const vtkIdType np = pd->GetNumberOfPoints();
  double b[6];
  pd->GetBounds(b);
  const double diag = std::hypot(b[1] - b[0], b[3] - b[2]);
  auto anyPoint = [&] { return static_cast<vtkIdType>(r.Integer(0, static_cast<int>(np) - 1)); };
  auto& loopsOrPolys = cells.Polys.empty() ? cells.Lines : cells.Polys;
  auto anyCell = [&](std::vector<std::vector<vtkIdType>>& v)
  { return static_cast<size_t>(r.Integer(0, static_cast<int>(v.size()) - 1)); };
  auto tensorAt = [&](vtkIdType i, const double t[9])
  {
    if (metric->GetNumberOfComponents() == 9)
    {
      metric->SetTuple(i, t);
    }
  };
  std::ostringstream what;
  switch (r.Integer(0, 19))
  {
    case 0:
    case 1:
    {
      const vtkIdType i = anyPoint();
      const double s = diag * std::pow(10.0, r.Integer(-6, 0));
      double x[3];
      pts->GetPoint(i, x);
      x[0] += r.Uniform(-s, s);
      x[1] += r.Uniform(-s, s);
      pts->SetPoint(i, x);
      what << "point " << i << " moved by up to " << s;
      break;
    }
    case 2:
    {
      const vtkIdType i = anyPoint(), j = anyPoint();
      pts->SetPoint(i, pts->GetPoint(j));
      what << "point " << i << " moved onto point " << j;
      keep = i == j;
      break;
    }
    case 3:
    {
      const vtkIdType i = anyPoint();
      double x[3];
      pts->GetPoint(i, x);
      x[2] += diag * std::pow(10.0, r.Integer(-12, -2));
      pts->SetPoint(i, x);
      what << "point " << i << " off the plane by " << x[2];
      break;
    }
    case 4:
    {
      const vtkIdType i = anyPoint();
      double x[3];
      pts->GetPoint(i, x);
      x[r.Integer(0, 1)] = r.Integer(0, 1) ? std::numeric_limits<double>::quiet_NaN()
                                           : std::numeric_limits<double>::infinity();
      pts->SetPoint(i, x);
      what << "point " << i << " not finite";
      break;
    }
    case 5:
    {
      if (cells.Lines.empty())
      {
        return Mutate(pd, cells, r, harmless);
      }
      auto& l = cells.Lines[anyCell(cells.Lines)];
      const size_t k = static_cast<size_t>(r.Integer(0, static_cast<int>(l.size()) - 1));
      l.insert(l.begin() + static_cast<long>(k), l[k]);
      what << "a loop point repeated";
      keep = true;
      break;
    }
    case 6:
    {
      auto& c = loopsOrPolys[anyCell(loopsOrPolys)];
      std::reverse(c.begin(), c.end());
      what << "a cell reversed";
      keep = true;
      break;
    }
    case 7:
    {
      if (loopsOrPolys.size() < 2)
      {
        return Mutate(pd, cells, r, harmless);
      }
      loopsOrPolys.erase(loopsOrPolys.begin() + static_cast<long>(anyCell(loopsOrPolys)));
      what << "a cell removed";
      break;
    }
    case 8:
    {
      loopsOrPolys.push_back(loopsOrPolys[anyCell(loopsOrPolys)]);
      what << "a cell duplicated";
      break;
    }
    case 9:
    {
      // A stray triangle (or loop) through random points.
      std::vector<vtkIdType> c{ anyPoint(), anyPoint(), anyPoint() };
      if (cells.Polys.empty())
      {
        c.push_back(c[0]);
      }
      loopsOrPolys.push_back(c);
      what << "a stray cell " << c[0] << " " << c[1] << " " << c[2];
      break;
    }
    case 10:
    {
      // An open polyline, or a vertex far outside.
      if (r.Integer(0, 1))
      {
        cells.Lines.push_back({ anyPoint(), anyPoint() });
        what << "an open polyline";
      }
      else
      {
        const vtkIdType id = pts->InsertNextPoint(b[1] + diag, b[3] + diag, b[4]);
        cells.Verts.push_back({ id });
        for (int k = 0; k < pd->GetPointData()->GetNumberOfArrays(); ++k)
        {
          vtkDataArray* a = pd->GetPointData()->GetArray(k);
          a->InsertNextTuple(a->GetTuple(0));
        }
        what << "a vertex outside";
        keep = true;
      }
      break;
    }
    case 11:
    case 12:
    {
      const vtkIdType i = anyPoint();
      const int kind = r.Integer(0, 2);
      const double v = kind == 0 ? std::numeric_limits<double>::quiet_NaN()
        : kind == 1              ? -1.0
                                 : 0.0;
      const double t[9] = { v, 0, 0, 0, v, 0, 0, 0, 1 };
      tensorAt(i, t);
      what << "metric at " << i << (kind == 0 ? " NaN" : kind == 1 ? " negative" : " zero");
      break;
    }
    case 13:
    {
      const vtkIdType i = anyPoint();
      double t[9];
      metric->GetTuple(i, t);
      t[1] += 0.5 * (std::fabs(t[0]) + std::fabs(t[4]));
      tensorAt(i, t);
      what << "metric at " << i << " not symmetric";
      break;
    }
    case 14:
    {
      const vtkIdType i = anyPoint();
      const double f = std::pow(10.0, r.Integer(0, 1) ? r.Integer(4, 12) : -r.Integer(4, 12));
      double t[9];
      metric->GetTuple(i, t);
      for (double& x : t)
      {
        x *= f;
      }
      tensorAt(i, t);
      what << "metric at " << i << " times " << f;
      break;
    }
    case 15:
    {
      const vtkIdType i = anyPoint();
      double t[9];
      metric->GetTuple(i, t);
      const double a = std::pow(10.0, r.Integer(2, 6)), c = std::cos(r.Uniform(0, M_PI)),
                   s = std::sin(std::acos(c));
      const double l1 = t[0] / (a * a), l2 = t[0];
      const double m[9] = { l1 * c * c + l2 * s * s, (l1 - l2) * c * s, 0, (l1 - l2) * c * s,
        l1 * s * s + l2 * c * c, 0, 0, 0, l2 };
      tensorAt(i, m);
      what << "metric at " << i << " of aspect ratio " << a;
      break;
    }
    case 16:
    {
      // The direction array (read in the direction/size/aspect mode): a vector scaled by any
      // positive factor is the same direction; zero, NaN or out of the plane is not.
      vtkDataArray* x2 = pd->GetPointData()->GetArray("X2");
      const vtkIdType i = anyPoint();
      double d[3];
      x2->GetTuple(i, d);
      const int kind = r.Integer(0, 3);
      const double f = std::pow(10.0, r.Integer(-300, 300));
      const double v[4][3] = { { d[0] * f, d[1] * f, d[2] * f }, { 0.0, 0.0, 0.0 },
        { std::numeric_limits<double>::quiet_NaN(), d[1], d[2] }, { 0.0, 0.0, 1.0 } };
      x2->SetTuple(i, v[kind]);
      what << "direction at " << i
           << (kind == 0      ? " times " + std::to_string(f)
                  : kind == 1 ? " zero"
                  : kind == 2 ? " NaN"
                              : " along z");
      keep = kind == 0;
      break;
    }
    case 17:
    {
      // The size or aspect ratio arrays.
      const bool size = r.Integer(0, 1);
      vtkDataArray* a = pd->GetPointData()->GetArray(size ? "BaseSize" : "AspectRatio");
      const vtkIdType i = anyPoint();
      const double values[] = { 0.0, -1.0, 0.5, std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::infinity(), 1e-300, 1e300, 1e6 };
      const double v = values[r.Integer(0, 7)];
      a->SetTuple1(i, v);
      what << (size ? "size" : "aspect ratio") << " at " << i << " " << v;
      break;
    }
    default:
    {
      // Every tensor scaled: cells far larger than the domain, or far too many of them.
      const double f = std::pow(10.0, r.Integer(-8, 4));
      for (vtkIdType i = 0; i < metric->GetNumberOfTuples(); ++i)
      {
        double t[9];
        metric->GetTuple(i, t);
        for (double& x : t)
        {
          x *= f;
        }
        tensorAt(i, t);
      }
      what << "every metric times " << f;
      keep = f == 1.0;
      break;
    }
  }
  harmless = harmless && keep;
  return what.str();
}

/// One random setting of the mesher's properties (the ParaView panel's and aqmesh's options),
/// within their documented ranges; returns what it set.
std::string SetOption(vtkAnisotropicQuadMesher* m, Random& r)
{
  std::ostringstream what;
  switch (r.Integer(0, 19))
  {
    case 0:
      m->SetOutputMode(r.Integer(0, 2));
      what << "output mode " << m->GetOutputMode();
      break;
    case 1:
      m->SetMergeScore(r.Integer(0, 1));
      m->SetAugmentDepth(r.Integer(0, 20));
      what << "merge score " << m->GetMergeScore() << ", augment " << m->GetAugmentDepth();
      break;
    case 2:
      m->SetValenceCost(r.Uniform(0.0, 10.0));
      m->SetRecutTriangles(r.Integer(0, 1));
      what << "valence cost " << m->GetValenceCost() << ", recut " << m->GetRecutTriangles();
      break;
    case 3:
      m->SetAlignmentSweeps(r.Integer(0, 40));
      m->SetSmoothingIterations(r.Integer(0, 40));
      what << "sweeps " << m->GetAlignmentSweeps() << ", smoothing " << m->GetSmoothingIterations();
      break;
    case 4:
      m->SetSlideBoundary(r.Integer(0, 1));
      m->SetRepairEdgeLengths(r.Integer(0, 1));
      what << "slide " << m->GetSlideBoundary() << ", repair " << m->GetRepairEdgeLengths();
      break;
    case 5:
      m->SetGlobalAlignment(r.Integer(0, 1));
      m->SetGlobalAlignmentMaxNodes(r.Integer(0, 3) * 1000);
      m->SetGlobalAlignmentWindowRings(r.Integer(0, 8));
      m->SetRotatePoorQuads(r.Integer(0, 1));
      m->SetRepairAlignment(r.Integer(0, 1));
      what << "global alignment " << m->GetGlobalAlignment() << " up to "
           << m->GetGlobalAlignmentMaxNodes() << ", window " << m->GetGlobalAlignmentWindowRings()
           << ", rotations " << m->GetRotatePoorQuads() << ", alignment repair "
           << m->GetRepairAlignment();
      break;
    case 6:
      m->SetSizeScale(std::pow(2.0, r.Uniform(-1.5, 3.0)));
      what << "size scale " << m->GetSizeScale();
      break;
    case 7:
      m->SetFeatureAngle(r.Integer(0, 1) ? r.Uniform(0.0, 180.0) : 180.0 * r.Integer(0, 1));
      what << "feature angle " << m->GetFeatureAngle();
      break;
    case 8:
      m->SetMaximumBoundaryTurn(
        r.Integer(0, 1) ? r.Uniform(5.0, 180.0) : 5.0 + 175.0 * r.Integer(0, 1));
      what << "maximum boundary turn " << m->GetMaximumBoundaryTurn();
      break;
    case 9:
      // Within the range that keeps quads at curved walls valid (README.md: 0, the limit off, and
      // 1 fold them; 0.5, the default, is valid everywhere measured).
      m->SetBoundarySagittaRatio(r.Uniform(0.05, 0.5));
      what << "sagitta ratio " << m->GetBoundarySagittaRatio();
      break;
    case 10:
      m->SetOrientIsotropicRegions(r.Integer(0, 1));
      m->SetInterpolateScatteredMetric(r.Integer(0, 1));
      what << "cross field " << m->GetOrientIsotropicRegions() << ", interpolate scattered "
           << m->GetInterpolateScatteredMetric();
      break;
    case 11:
      m->SetSeed(r.Integer(-1000, 1000000));
      what << "seed " << m->GetSeed();
      break;
    case 12:
      m->SetMaximumNumberOfIterations(r.Integer(0, 3) * r.Integer(0, 200));
      what << "iterations " << m->GetMaximumNumberOfIterations();
      break;
    case 13:
      m->SetInitialConfiguration(r.Integer(0, 2));
      what << "initial " << m->GetInitialConfiguration();
      break;
    case 14:
      m->SetOutputRectangles(r.Integer(0, 1));
      what << "rectangles " << m->GetOutputRectangles();
      break;
    case 15:
    case 16:
      m->SetMetricMode(vtkAnisotropicMeshingBase::DIRECTION_SIZE_ASPECT);
      m->SetDirectionArray("X2");
      m->SetSizeArray(r.Integer(0, 3) ? "BaseSize" : "(constant)");
      m->SetAspectRatioArray(r.Integer(0, 3) ? "AspectRatio" : "(constant)");
      m->SetUniformSize(r.Uniform(0.5, 20.0));
      m->SetUniformAspectRatio(std::pow(10.0, r.Uniform(0.0, 2.0)));
      what << "direction/size/aspect " << m->GetSizeArray() << " " << m->GetAspectRatioArray();
      break;
    default:
      m->SetMetricMode(vtkAnisotropicMeshingBase::UNIFORM);
      m->SetUniformSize(r.Integer(0, 3) ? 0.0 : r.Uniform(0.5, 20.0)); // 0: the default size
      m->SetUniformAspectRatio(std::pow(10.0, r.Uniform(0.0, 2.0)));
      m->SetUniformAngle(r.Uniform(-360.0, 360.0));
      what << "uniform " << m->GetUniformSize() << " " << m->GetUniformAspectRatio() << " "
           << m->GetUniformAngle();
      break;
  }
  return what.str();
}

using aqmtest::FieldString;

struct Tally
{
  int Meshed = 0, Errors = 0;
};

void RunOne(const std::string& dataDir, uint64_t seed, Tally& tally)
{
  Random r(seed);
  const char* cases[] = { "tiny_square.vtp", "rect30.vtp", "holes_reentrant.vtp",
    "fig11_domain.vtp", "fig10_disk.vtp" };
  const std::string name = cases[r.Integer(0, 4)];
  vtkSmartPointer<vtkPolyData> input = vtkSmartPointer<vtkPolyData>::New();
  input->DeepCopy(aqmtest::ReadCase(dataDir, name));
  Cells cells(input);
  std::ostringstream what;
  what << "seed " << seed << ": " << name;
  // The input mutated, the options changed, or both.
  const int kind = r.Integer(0, 2);
  const int mutations = kind == 1 ? 0 : r.Integer(1, 3);
  bool harmless = true; // every mutation leaves the input valid
  for (int k = 0; k < mutations; ++k)
  {
    what << (k ? "; " : ": ") << Mutate(input, cells, r, harmless);
  }
  cells.Write(input);
  input->GetPoints()->Modified();
  input->GetPointData()->GetArray("Metric")->Modified();

  vtkNew<vtkAnisotropicQuadMesher> mesher;
  aqmtest::ErrorCapture errors(mesher);
  mesher->SetInputData(input);
  mesher->SetMetricMode(vtkAnisotropicQuadMesher::TENSOR);
  mesher->SetTensorArray("Metric");
  mesher->SetMaximumNumberOfNodes(5000);
  mesher->SetSeed(static_cast<int>(seed % 1000));
  const int options = kind == 0 ? 0 : r.Integer(1, 4);
  for (int k = 0; k < options; ++k)
  {
    what << (k || mutations ? "; " : ": ") << SetOption(mesher, r);
  }
  std::cout << what.str() << std::flush; // before the run: a hang shows which input
  const auto t0 = std::chrono::steady_clock::now();
  mesher->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  vtkPolyData* packed = mesher->GetPackedCells();
  std::cout << ": " << seconds << " s: ";
  if (errors.Count > errors.Warnings)
  {
    ++tally.Errors;
    const size_t at = errors.Text.find("): ");
    std::string message = at == std::string::npos ? errors.Text : errors.Text.substr(at + 3);
    while (!message.empty() && message.back() == '\n')
    {
      message.pop_back();
    }
    std::cout << "error: " << message.substr(0, 300) << std::endl;
    AQM_CHECK(message.size() > 10, what.str() << ": the error says what is wrong");
    // A valid input (a bundled one, or one changed harmlessly) with options in their ranges
    // meshes, unless it asks for too many nodes.
    AQM_CHECK(!harmless || message.find("more than the limit") != std::string::npos,
      what.str() << ": a valid input with options in range meshes, got " << message);
    AQM_CHECK(mesh->GetNumberOfPoints() == 0 && mesh->GetNumberOfCells() == 0 &&
        packed->GetNumberOfPoints() == 0 && packed->GetNumberOfCells() == 0,
      what.str() << ": an error leaves both outputs empty");
    return;
  }
  ++tally.Meshed;
  const std::string validity = FieldString(mesh, "MeshValidity");
  const int mode = mesher->GetOutputMode();
  bool typesRight = mesh->GetNumberOfCells() > 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    const int type = mesh->GetCellType(c);
    typesRight = typesRight &&
      (mode == vtkAnisotropicQuadMesher::ALL_QUAD       ? type == VTK_QUAD
          : mode == vtkAnisotropicQuadMesher::TRIANGLES ? type == VTK_TRIANGLE
                                                        : type == VTK_QUAD || type == VTK_TRIANGLE);
  }
  std::cout << mesh->GetNumberOfCells() << " cells" << std::endl;
  AQM_CHECK(
    typesRight, what.str() << ": cells of the mode's types (all quads by default), and some");
  AQM_CHECK(aqmtest::IsValidMesh(validity), what.str() << ": a valid mesh, got " << validity);
}
}

/// The case that hung before the packing's node cap (a fuzzed input): holes_reentrant with the
/// tensor at loop point 35 1e8 times larger, a spot of sizes 1e-4 that the node-count prediction
/// (the metric's integral, sampled) misses; the frontal insertion went on filling it.
void CheckNodeCap(const std::string& dataDir)
{
  vtkSmartPointer<vtkPolyData> input = vtkSmartPointer<vtkPolyData>::New();
  input->DeepCopy(aqmtest::ReadCase(dataDir, "holes_reentrant.vtp"));
  vtkDataArray* metric = input->GetPointData()->GetArray("Metric");
  double t[9];
  metric->GetTuple(35, t);
  for (double& x : t)
  {
    x *= 1e8;
  }
  metric->SetTuple(35, t);
  vtkNew<vtkAnisotropicQuadMesher> mesher;
  aqmtest::ErrorCapture errors(mesher);
  mesher->SetInputData(input);
  mesher->SetMetricMode(vtkAnisotropicQuadMesher::TENSOR);
  mesher->SetTensorArray("Metric");
  mesher->Update();
  AQM_CHECK(errors.Text.find("the packing exceeded") != std::string::npos &&
      errors.Text.find("that the metric's integral predicts") != std::string::npos,
    "a spot of tiny sizes the prediction misses: an error, got " << errors.Text);
  AQM_CHECK(mesher->GetOutput()->GetNumberOfCells() == 0 &&
      mesher->GetPackedCells()->GetNumberOfPoints() == 0,
    "a spot of tiny sizes: both outputs empty");
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestFuzzInputs DATA_DIR [COUNT [FIRST_SEED]]\n";
    return 2;
  }
  const int count = argc > 2 ? std::atoi(argv[2]) : 96;
  const uint64_t first = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  CheckNodeCap(argv[1]);
  Tally tally;
  for (int i = 0; i < count; ++i)
  {
    RunOne(argv[1], first + static_cast<uint64_t>(i), tally);
  }
  std::cout << tally.Meshed << " meshed, " << tally.Errors << " errors\n";
  return aqmtest::Finish("TestFuzzInputs");
}
