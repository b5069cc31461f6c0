// aqmesh: the command line of the anisotropic quad mesher.
//
//   aqmesh INPUT [OUTPUT.vtu|.vtk|.msh ...] [--packed OUT.vtp] [metric options] [--stats] ...
//
// Exit codes: 0 success, 1 bad input or failed meshing (message on stderr), 2 bad command line.
#include "aqmRender.h"
#include "aqmVTKInput.h"
#include "vtkAnisotropicQuadMesher.h"
#include "vtkCellType.h"
#include "vtkGmshMeshWriter.h"
#include "vtkHessianMetric.h"
#include "vtkRectanglePacking.h"

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkFieldData.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkVersion.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

namespace
{
const char* Usage = R"(usage: aqmesh INPUT [OUTPUT.vtu|.vtk|.msh ...] [--packed OUT.vtp] [options]

Anisotropic quad meshing by close packing of rectangular cells (Shimada, Yamada and Itoh). With an
OUTPUT, writes the mesh (steps 1-7: packing, anisotropic Delaunay triangulation, merging into quads,
splitting to an all-quad mesh); with --packed, writes the packed cells and their centres (the nodes).
At least one of the two is needed.

INPUT is .vtp, .vtu or legacy .vtk: polygonal cells covering the domain (a background mesh carrying
the metric), or closed polylines only (outer loops and holes by even-odd nesting).

OUTPUT: one or more files, each written in the format of its extension (the same mesh in each):
  .vtu   VTK XML unstructured grid (appended), with the metric, the quality arrays,
         BoundaryLoop (at each point: 0 inside, k on the boundary loop k of the .msh below) and
         BoundaryCurve (0 inside, c on a boundary point whose next edge is on curve c below)
  .vtk   legacy VTK, binary, the same arrays
  .msh   Gmsh MSH 4.1 ASCII, for deal.II, FEniCS/dolfinx, MFEM: nodes and elements only, the 2D
         physical group 1 "domain" (every cell) and one 1D physical group per boundary loop,
         tag k "boundary_k": boundary_1 the largest loop (the outer boundary), then the holes,
         and one per boundary curve, "curve_c" (the loops cut at the input's corners, numbered
         loop by loop, each from its lowest corner: a rectangle's bottom, right, top, left are
         1 to 4) (line elements with the domain on their left; node tag = point index + 1);
         with --regions, the 2D groups "region_L" instead of "domain" and the 1D groups
         "interface_A_B" (the lines between two regions' cells)

Metric (final quad edge lengths h_i along the eigenvectors e_i: M = sum e_i e_i^T / h_i^2):
  --tensors NAME         point tensor array, 9 or 6 (XX YY ZZ XY YZ XZ) components (default: none)
  --direction NAME       point vector array: the short-side direction X2 (the paper's minor axis)
                         (default: none)
  --size NAME|NUMBER     base size along X2: point array or constant   (default: bbox diagonal/30)
  --aspect NAME|NUMBER   aspect ratio >= 1: point array or constant    (default 1)
  --angle DEGREES        uniform metric only: angle of the long side    (default 0)
  (no --tensors/--direction/--hessian: a uniform metric from --size, --aspect, --angle)

Metric from a solution (INPUT the mesh it was computed on: the same domain is meshed again):
  --hessian NAME[,NAME...]  point arrays of the solution, each component a field: the metric
                         optimal for their linear interpolation error in the L^p norm, from
                         their Hessians (least-squares quadratic fits; several fields: each
                         relative to its range, intersected)            (default: none)
  --elements N           the number of quads asked (the metric's complexity; --size-scale S
                         then divides it by S^2)                        (default 2000)
  --error-norm P|inf     the p of that norm, >= 1; smaller p refines weak features too
                                                                        (default 2)
  --min-size H, --max-size H  bounds of the sizes (default 1e-5 and 0.25 times the bbox diagonal)
  --max-aspect A         largest aspect ratio                           (default 100)
  --gradation B          sizes grow by at most about B per element (1: no gradation)
                                                                        (default 1.3)

Options:
  --packed FILE          also write the packed cells (.vtp): one rectangle and one vertex per node
                         (default: not written)
  --mode all-quad|quad-dominant|triangles   the stage written to OUTPUT     (default all-quad)
  --cells quad|quad8|quad9   all-quad mode: linear quads, or second-order ones with a node at
                         the middle of each edge (on the input boundary for boundary edges)
                         and, quad9, at the centre; VTK_QUADRATIC_QUAD / VTK_BIQUADRATIC_QUAD
                         in .vtu and .vtk, Gmsh types 16 / 10 (3-node boundary lines, type
                         8) in .msh                                      (default quad)
  --regions NAME         cell array of INPUT's polygonal cells labelling regions (materials) by
                         whole numbers: each cell of the mesh in one region (its label in the
                         cell array Region), the interfaces' nodes shared, their ends corners;
                         in .msh one 2D physical group per region, "region_L"  (default: none)
  --periodic DX,DY       periodic boundaries: every boundary curve (between two corners) that is
                         another translated by (DX, DY), their points matching one for one,
                         gets that curve's nodes translated; the .vtu's point array
                         PeriodicSource gives each such point its source, the .msh a $Periodic
                         section; twice for a cell periodic both ways; with --regions, the
                         regions must meet both curves at the same places
                                                                        (default: none)
  --periodic-rotation CX,CY,DEG  the same for the curves that a rotation by DEG degrees
                         (counter-clockwise) about (CX, CY) pairs: the two sides of a sector
                                                                        (default: none)
  --score metric|paper   ranking of the triangle pairs merged into quads: in metric space, or the
                         paper's direction score Omega                  (default metric)
  --augment N            longest augmenting path re-pairing leftover triangles, taken when it
                         gains (0: none)                                 (default 6)
  --valence-cost C       clean-up moving leftover triangles across quads: what removing one
                         irregular node is worth against the quads' scores (0: none) (default 0.3)
  --no-recut             no recut of leftover triangles with the quads between them (default:
                         recut where that removes at least three irregular vertices)
  --no-defect-repair     no repair of the packed nodes' lattice defects (default: nodes deleted
                         or moved where that removes irregular vertices, up to 10,000 nodes)
  --alignment N          alignment sweeps of the all-quad mesh           (default 5)
  --smoothing N          smoothing sweeps of the all-quad mesh           (default 4)
  --no-slide             keep boundary nodes in place in the alignment and the smoothing
                         (default: they slide along the boundary)
  --no-length-repair     no edge-length repair after the smoothing (default: nodes with an
                         edge outside the metric band move to bring it in)
  --no-global-alignment  no global alignment solve at the very end (default: one sparse
                         least-squares solve aligns the edges with the metric's axes)
  --no-alignment-polish  no plain least-squares polish after the global solve (default: run
                         when the 90th percentile is past 10 degrees, kept only if it lowers
                         it and the share past 10, the median within 2, the worst quad within
                         0.01 or at least 0.5)
  --no-alignment-repair  no repair of the alignment's 90th percentile after the global solve
                         (default: nodes move to bring edges within 10 degrees, edges within
                         the percentile going no further off than they were or than 10; none
                         with --smoothing 0; off is better for error-driven adaptation)
  --no-rotate            no edge rotations at quads below a metric scaled Jacobian of 0.3
                         after the smoothing (default: rotated where that raises the worse
                         of the two quads by more than 0.05; none with --smoothing 0)
  --global-alignment-max-nodes N  the global solve's largest count of free nodes: past it, it
                         moves a window of at most N of them, where the 90th percentile of
                         alignment is past 5 degrees (its cost grows faster than the node
                         count: 83k quads, 59 s on all, 7 s without)   (default 30000)
  --global-alignment-window R  that window: the nodes with an edge more than 5 degrees off the
                         metric's axes, the worst first, and R rings around them (0: no
                         window, such meshes skip the solve)           (default 6)
  --size-scale S         multiply every size by S                       (default 1)
  --feature-angle DEG    corner threshold on the boundary's turning angle (default 30; vertices
                         turning by more than --max-boundary-turn are corners too)
  --max-boundary-turn DEG  largest turning of the boundary over one cell (default 50)
  --sagitta-ratio R      along curved walls, cells short enough that a chord of two leaves
                         the wall by at most R times their height (0: off)
                                                                        (default 0.5)
  --interpolate-scattered  a metric at loops' points and vertex cells: interpolate it over
                         their Delaunay triangulation (default: Laplacian smoothing on a grid)
  --no-cross-field       leave the axes of an isotropic metric as its decomposition gives them
                         (default: a smooth cross field, from the boundary and the metric's
                         axes where it has them)
  --seed N               seed of the packing                            (default 1)
  --max-iterations N     dynamic-simulation steps at most               (default 200)
  --max-nodes N          refuse metrics predicting more nodes           (default 5000000)
  --initial phase|lattice|quadtree  initial configuration: a periodic global parametrization's
                         lattice (falls back to lattice where the metric is isotropic somewhere
                         or uniform, or the domain too fine for its grid; --stats: PhaseLattice),
                         frontal insertion along the metric's axes, or the paper's quadtree
                                                                        (default phase)
  --threads N            worker threads (same result for any N)         (default: all cores)
  --png FILE             also render the result (the mesh, or else the packing) to a PNG, 800x800;
                         needs an X display (run under xvfb-run on a headless machine)
                         (default: no image)
  --png-metric FILE      also render the requested anisotropy to a PNG, 800x800: the domain and,
                         at about 300 mesh points, the ellipse whose axes are the requested edge
                         lengths (the paper's Figures 10a and 11a); needs an OUTPUT and a display
                         (default: no image)
  --stats                print the figures as JSON on stdout: packing, the metric (its limit along
                         curved walls, cross field and turn), and mesh quality and validity
                         (with --periodic or --periodic-rotation, "Periodic": the image
                         curves and points)
                         (default: off)
  --progress             print the stage and the share of the work done on stderr: on a terminal
                         one line rewritten in place, otherwise a line per stage and per tenth
                         of the work (default: on when stderr is a terminal)
  --no-progress          no progress, even on a terminal
  --help                 this text
  --version              the version, and that of the VTK it was built against

Exit codes: 0 success (warnings, "aqmesh: warning: ...", on stderr); 1 bad input or meshing error
(message on stderr, no output file left behind); 2 bad command line.
)";

/// Collects VTK's error messages so that they reach stderr once, without the VTK banner; warnings
/// apart (they are printed, and the run goes on). Only the first error is kept: the one that says
/// what is wrong (a reader's, the filter's); the pipeline's executive follows it with its own
/// ("Algorithm ... returned failure for request: ..."), which says nothing more.
class ErrorCollector : public vtkOutputWindow
{
public:
  static ErrorCollector* New();
  vtkTypeMacro(ErrorCollector, vtkOutputWindow);
  void DisplayErrorText(const char* t) override
  {
    if (this->Text.empty())
    {
      this->Text = t;
    }
  }
  void DisplayWarningText(const char* t) override { this->Warnings.emplace_back(t); }
  void DisplayGenericWarningText(const char* t) override { this->Warnings.emplace_back(t); }
  void DisplayText(const char*) override {}
  std::string Text;
  std::vector<std::string> Warnings; ///< one per warning
};
vtkStandardNewMacro(ErrorCollector);

/// Prints a filter's progress events on stderr (--progress): its progress text (the stage) and
/// the share done. On a terminal one line, rewritten in place and cleared by Finish; otherwise a
/// line whenever the stage changes or another tenth of the work is done. Nothing once an error
/// was collected (the executive still reports 100% after a failed request).
class ProgressPrinter : public vtkCommand
{
public:
  static ProgressPrinter* New() { return new ProgressPrinter; }
  vtkTypeMacro(ProgressPrinter, vtkCommand);

  void Start(bool terminal, const ErrorCollector* errors)
  {
    this->Terminal = terminal;
    this->Errors = errors;
  }

  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    if (this->Errors && !this->Errors->Text.empty())
    {
      return;
    }
    auto* algorithm = vtkAlgorithm::SafeDownCast(caller);
    const char* text = algorithm ? algorithm->GetProgressText() : nullptr;
    const std::string stage = text && *text ? text : this->Stage.empty() ? "Starting" : this->Stage;
    const int percent = static_cast<int>(100.0 * *static_cast<double*>(data));
    if (this->Terminal)
    {
      // Back to the line's start, the line cleared to its end ("\033[K"): no leftovers of a
      // longer line, however wide the terminal.
      std::cerr << "\r\033[Kaqmesh: " << stage << " " << percent << "%" << std::flush;
      this->Shown = true;
    }
    else if (stage != this->Stage || percent / 10 != this->Tenth)
    {
      std::cerr << "aqmesh: " << stage << " " << percent << "%\n";
    }
    this->Stage = stage;
    this->Tenth = percent / 10;
  }

  /// Clears the terminal's line, so that what follows starts on a clean one.
  void Finish()
  {
    if (this->Terminal && this->Shown)
    {
      std::cerr << "\r\033[K" << std::flush;
      this->Shown = false;
    }
  }

private:
  bool Terminal = false;
  const ErrorCollector* Errors = nullptr;
  std::string Stage;
  int Tenth = -1;
  bool Shown = false;
};

bool EndsWith(const std::string& s, const std::string& e)
{
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

bool ParseNumber(const std::string& s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && !s.empty();
}

/// A VTK error text without VTK's "ERROR: In file, line N, vtkClass (0x...): " prefix and the
/// trailing blank.
std::string Message(std::string msg)
{
  const size_t colon = msg.find("): ");
  if (colon != std::string::npos)
  {
    msg = msg.substr(colon + 3);
  }
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' '))
  {
    msg.pop_back();
  }
  return msg;
}

vtkSmartPointer<vtkDataSet> Read(const std::string& path, std::string& error)
{
  vtkSmartPointer<vtkDataSet> data;
  if (EndsWith(path, ".vtp"))
  {
    vtkNew<vtkXMLPolyDataReader> r;
    if (!r->CanReadFile(path.c_str()))
    {
      error = "cannot read '" + path + "' as VTK XML PolyData";
      return nullptr;
    }
    r->SetFileName(path.c_str());
    r->Update();
    data = r->GetOutput();
  }
  else if (EndsWith(path, ".vtu"))
  {
    vtkNew<vtkXMLUnstructuredGridReader> r;
    if (!r->CanReadFile(path.c_str()))
    {
      error = "cannot read '" + path + "' as VTK XML UnstructuredGrid";
      return nullptr;
    }
    r->SetFileName(path.c_str());
    r->Update();
    data = r->GetOutput();
  }
  else if (EndsWith(path, ".vtk"))
  {
    vtkNew<vtkDataSetReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    data = r->GetOutput();
  }
  else
  {
    error = "unknown input format of '" + path + "' (expected .vtp, .vtu or .vtk)";
    return nullptr;
  }
  if (!data)
  {
    error = "cannot read '" + path + "'";
    return nullptr;
  }
  // Any dataset: the filters read other datasets' cells as polygonal data (aqm::AsPolyData).
  return data;
}
}

int main(int argc, char* argv[])
{
  vtkNew<ErrorCollector> errors;
  vtkOutputWindow::SetInstance(errors);
  // VTK's logger would print every error and warning to stderr a second time, coloured and
  // time-stamped; the collector prints them once.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);

  std::string input, packed, png, pngMetric, tensors, direction, size, aspect, hessian;
  std::vector<std::string> hessianArrays; // --hessian's names
  std::vector<std::string> outputs;
  int mode = -1; // -1: no mesh (packing only)
  int cellType = VTK_QUAD;
  std::string regions;
  std::vector<std::array<double, 2>> periodic;         // --periodic's translations
  std::array<double, 3> rotation{ { 0.0, 0.0, 0.0 } }; // --periodic-rotation's
  double sizeScale = 1.0, valenceCost = 0.3, angle = 0.0, featureAngle = 30.0, maxNodes = 5e6,
         maxTurn = 50.0, sagittaRatio = 0.5;
  int seed = 1, maxIterations = 200, threads = 0, initial = 2;
  int score = 0, augment = 6, alignment = 5, smoothing = 4, globalMaxNodes = 30000,
      globalWindow = 6;
  bool slide = true, repairLengths = true, globalAlignment = true, conversionOption = false,
       recut = true, repairDefects = true, rotate = true, repairAlignment = true, crossField = true,
       polish = true, interpolateScattered = false;
  bool stats = false;
  double elements = 2000.0, errorNorm = 2.0, minSize = 0.0, maxSize = 0.0, maxAspect = 100.0,
         gradation = 1.3;
  bool hessianOption = false; // one of --elements ... --gradation given
  bool angleGiven = false, sizeGiven = false, aspectGiven = false, tensorsGiven = false,
       directionGiven = false;
  int progress = -1; // --progress 1, --no-progress 0, else on a terminal only
  // The conversion steps a flag turns off (each on by default).
  const std::pair<const char*, bool*> conversionSwitches[] = { { "--no-recut", &recut },
    { "--no-defect-repair", &repairDefects }, { "--no-slide", &slide },
    { "--no-length-repair", &repairLengths }, { "--no-global-alignment", &globalAlignment },
    { "--no-alignment-polish", &polish }, { "--no-alignment-repair", &repairAlignment },
    { "--no-rotate", &rotate } };
  auto bad = [](const std::string& m)
  {
    std::cerr << "aqmesh: " << m << "\n(aqmesh --help for usage)\n";
    return 2;
  };
  std::vector<std::string> args(argv + 1, argv + argc);
  for (size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    auto value = [&](std::string& out)
    {
      if (i + 1 >= args.size())
      {
        return false;
      }
      out = args[++i];
      return true;
    };
    auto number = [&](double& out)
    {
      std::string s;
      return value(s) && ParseNumber(s, out);
    };
    // An integral number in [lo, hi] (NaN and infinities fail the comparisons): converted to int
    // only then, since converting a double out of range is undefined.
    auto integer = [&](double& out, double lo, double hi)
    { return number(out) && out >= lo && out <= hi && out == std::floor(out); };
    double v = 0.0;
    const auto conversionSwitch = std::find_if(std::begin(conversionSwitches),
      std::end(conversionSwitches), [&](const auto& s) { return a == s.first; });
    if (conversionSwitch != std::end(conversionSwitches))
    {
      conversionOption = true;
      *conversionSwitch->second = false;
    }
    else if (a == "--help" || a == "-h")
    {
      std::cout << Usage;
      return 0;
    }
    else if (a == "--version")
    {
      std::cout << "aqmesh " << AQM_VERSION << " (VTK " << vtkVersion::GetVTKVersion() << ")\n";
      return 0;
    }
    else if (a == "--packed")
    {
      if (!value(packed))
        return bad("--packed needs a file name");
    }
    else if (a == "--png")
    {
      if (!value(png))
        return bad("--png needs a file name");
    }
    else if (a == "--png-metric")
    {
      if (!value(pngMetric))
        return bad("--png-metric needs a file name");
    }
    else if (a == "--tensors")
    {
      tensorsGiven = true;
      if (!value(tensors))
        return bad("--tensors needs an array name");
    }
    else if (a == "--direction")
    {
      directionGiven = true;
      if (!value(direction))
        return bad("--direction needs an array name");
    }
    else if (a == "--hessian")
    {
      if (!value(hessian) || hessian.empty())
        return bad("--hessian needs an array name");
      // The names, comma-separated, each trimmed of spaces.
      hessianArrays.clear();
      for (size_t at = 0; at <= hessian.size();)
      {
        const size_t comma = std::min(hessian.find(',', at), hessian.size());
        const std::string name = hessian.substr(at, comma - at);
        const size_t b = name.find_first_not_of(" \t"), e = name.find_last_not_of(" \t");
        if (b == std::string::npos)
          return bad("--hessian needs array names separated by single commas");
        hessianArrays.push_back(name.substr(b, e - b + 1));
        at = comma + 1;
      }
    }
    else if (a == "--elements")
    {
      hessianOption = true;
      if (!number(elements) || !(elements >= 1 && elements <= 1e9))
        return bad("--elements needs a number in [1, 1e9]");
    }
    else if (a == "--error-norm")
    {
      hessianOption = true;
      std::string s;
      if (!value(s))
        return bad("--error-norm needs a number >= 1 or 'inf'");
      if (s == "inf")
        errorNorm = 0.0;
      else if (!ParseNumber(s, errorNorm) || !(errorNorm >= 1 && errorNorm <= 1e6))
        return bad("--error-norm needs a number in [1, 1e6] or 'inf'");
    }
    else if (a == "--min-size" || a == "--max-size")
    {
      hessianOption = true;
      double& bound = a == "--min-size" ? minSize : maxSize;
      if (!number(bound) || !(bound > 0 && bound < 1e300))
        return bad(a + " needs a positive number");
    }
    else if (a == "--gradation")
    {
      hessianOption = true;
      if (!number(gradation) || !(gradation >= 1 && gradation <= 1e6))
        return bad("--gradation needs a number in [1, 1e6]");
    }
    else if (a == "--max-aspect")
    {
      hessianOption = true;
      if (!number(maxAspect) || !(maxAspect >= 1 && maxAspect <= 1e6))
        return bad("--max-aspect needs a number in [1, 1e6]");
    }
    else if (a == "--size")
    {
      sizeGiven = true;
      if (!value(size))
        return bad("--size needs an array name or a number");
    }
    else if (a == "--aspect")
    {
      aspectGiven = true;
      if (!value(aspect))
        return bad("--aspect needs an array name or a number");
    }
    else if (a == "--angle")
    {
      angleGiven = true;
      if (!number(angle) || !(std::fabs(angle) <= 360.0))
        return bad("--angle needs a number in [-360, 360]");
    }
    else if (a == "--size-scale")
    {
      if (!number(sizeScale) || !(sizeScale > 0))
        return bad("--size-scale needs a positive number");
    }
    else if (a == "--feature-angle")
    {
      if (!number(featureAngle) || !(featureAngle >= 0 && featureAngle <= 180))
        return bad("--feature-angle needs a number in [0, 180]");
    }
    else if (a == "--seed")
    {
      if (!integer(v, -2147483648.0, 2147483647.0))
        return bad("--seed needs an integer");
      seed = static_cast<int>(v);
    }
    else if (a == "--max-iterations")
    {
      if (!integer(v, 0.0, 100000.0))
        return bad("--max-iterations needs an integer in [0, 100000]");
      maxIterations = static_cast<int>(v);
    }
    else if (a == "--max-nodes")
    {
      if (!integer(maxNodes, 1.0, 1e15))
        return bad("--max-nodes needs a positive integer");
    }
    else if (a == "--threads")
    {
      if (!integer(v, 1.0, 4096.0))
        return bad("--threads needs an integer in [1, 4096]");
      threads = static_cast<int>(v);
    }
    else if (a == "--initial")
    {
      std::string s;
      if (!value(s) || (s != "lattice" && s != "quadtree" && s != "phase"))
        return bad("--initial needs 'phase', 'lattice' or 'quadtree'");
      initial = s == "quadtree" ? 1 : s == "phase" ? 2 : 0;
    }
    else if (a == "--stats")
    {
      stats = true;
    }
    else if (a == "--progress" || a == "--no-progress")
    {
      progress = a == "--progress" ? 1 : 0;
    }
    else if (a == "--mode")
    {
      std::string m;
      if (!value(m) || (m != "all-quad" && m != "quad-dominant" && m != "triangles"))
        return bad("--mode needs all-quad, quad-dominant or triangles");
      mode = m == "all-quad" ? 0 : (m == "quad-dominant" ? 1 : 2);
    }
    else if (a == "--periodic")
    {
      std::string s;
      const size_t comma = value(s) ? s.find(',') : std::string::npos;
      std::array<double, 2> t{ 0.0, 0.0 };
      if (comma == std::string::npos || !ParseNumber(s.substr(0, comma), t[0]) ||
        !ParseNumber(s.substr(comma + 1), t[1]) || !std::isfinite(t[0]) || !std::isfinite(t[1]) ||
        (t[0] == 0.0 && t[1] == 0.0))
        return bad("--periodic needs a translation DX,DY of two finite numbers, not both 0");
      if (periodic.size() == 2)
        return bad("--periodic is given at most twice");
      periodic.push_back(t);
    }
    else if (a == "--periodic-rotation")
    {
      std::string s;
      std::array<double, 3> r{ { 0.0, 0.0, 0.0 } };
      bool ok = value(s);
      for (int k = 0; ok && k < 3; ++k)
      {
        const size_t comma = k < 2 ? s.find(',') : s.size();
        ok = comma != std::string::npos && ParseNumber(s.substr(0, comma), r[k]) &&
          std::isfinite(r[k]);
        s = comma < s.size() ? s.substr(comma + 1) : std::string();
      }
      if (!ok || r[2] == 0.0)
        return bad("--periodic-rotation needs CX,CY,DEG: three finite numbers, DEG not 0");
      rotation = r;
    }
    else if (a == "--regions")
    {
      if (!value(regions) || regions.empty())
        return bad("--regions needs a cell array name");
    }
    else if (a == "--cells")
    {
      std::string c;
      if (!value(c) || (c != "quad" && c != "quad8" && c != "quad9"))
        return bad("--cells needs quad, quad8 or quad9");
      cellType =
        c == "quad" ? VTK_QUAD : (c == "quad8" ? VTK_QUADRATIC_QUAD : VTK_BIQUADRATIC_QUAD);
    }
    else if (a == "--score")
    {
      conversionOption = true;
      std::string s;
      if (!value(s) || (s != "metric" && s != "paper"))
        return bad("--score needs 'metric' or 'paper'");
      score = s == "paper" ? 1 : 0;
    }
    else if (a == "--augment")
    {
      conversionOption = true;
      if (!integer(v, 0.0, 20.0))
        return bad("--augment needs an integer in [0, 20]");
      augment = static_cast<int>(v);
    }
    else if (a == "--valence-cost")
    {
      conversionOption = true;
      if (!number(valenceCost) || !(valenceCost >= 0 && valenceCost <= 10))
        return bad("--valence-cost needs a number in [0, 10]");
    }
    else if (a == "--alignment" || a == "--smoothing")
    {
      conversionOption = true;
      if (!integer(v, 0.0, 1000.0))
        return bad(a + " needs an integer in [0, 1000]");
      (a == "--alignment" ? alignment : smoothing) = static_cast<int>(v);
    }
    else if (a == "--no-cross-field")
    {
      crossField = false;
    }
    else if (a == "--interpolate-scattered")
    {
      interpolateScattered = true;
    }
    else if (a == "--global-alignment-max-nodes")
    {
      conversionOption = true;
      if (!integer(v, 0.0, 2147483647.0))
        return bad("--global-alignment-max-nodes needs a non-negative integer");
      globalMaxNodes = static_cast<int>(v);
    }
    else if (a == "--global-alignment-window")
    {
      conversionOption = true;
      if (!integer(v, 0.0, 1000.0))
        return bad("--global-alignment-window needs an integer in [0, 1000]");
      globalWindow = static_cast<int>(v);
    }
    else if (a == "--max-boundary-turn")
    {
      if (!number(maxTurn) || !(maxTurn >= 5 && maxTurn <= 180))
        return bad("--max-boundary-turn needs a number in [5, 180]");
    }
    else if (a == "--sagitta-ratio")
    {
      if (!number(sagittaRatio) || !(sagittaRatio >= 0 && sagittaRatio <= 1e6))
        return bad("--sagitta-ratio needs a number in [0, 1e6]");
    }
    else if (!a.empty() && a[0] == '-')
    {
      return bad("unknown option " + a);
    }
    else if (input.empty())
    {
      input = a;
    }
    else if (std::find(outputs.begin(), outputs.end(), a) != outputs.end())
    {
      return bad("OUTPUT '" + a + "' given twice");
    }
    else
    {
      outputs.push_back(a);
    }
  }
  if (input.empty())
  {
    return bad("no input file");
  }
  if (packed.empty() && outputs.empty())
  {
    return bad("no output: give OUTPUT.vtu (the mesh) or --packed OUT.vtp (the packed cells)");
  }
  if (!packed.empty() && !EndsWith(packed, ".vtp"))
  {
    return bad("--packed writes VTK XML PolyData: the name must end in .vtp");
  }
  for (const auto& output : outputs)
  {
    if (!EndsWith(output, ".vtu") && !EndsWith(output, ".vtk") && !EndsWith(output, ".msh"))
    {
      return bad(
        "OUTPUT must end in .vtu (VTK XML), .vtk (legacy) or .msh (Gmsh 4.1): '" + output + "'");
    }
  }
  if (outputs.empty() && mode >= 0)
  {
    return bad("--mode needs an OUTPUT mesh file");
  }
  if (cellType != VTK_QUAD && (outputs.empty() || mode > 0))
  {
    return bad("--cells quad8 and quad9 need an OUTPUT mesh file and the all-quad --mode");
  }
  if (!regions.empty() && outputs.empty())
  {
    return bad("--regions needs an OUTPUT mesh file");
  }
  if (outputs.empty() && conversionOption)
  {
    std::string names = "--score, --augment, --valence-cost, --alignment, --smoothing, "
                        "--global-alignment-max-nodes, --global-alignment-window";
    for (const auto& s : conversionSwitches)
    {
      names += std::string(", ") + s.first;
    }
    return bad(names + " need an OUTPUT mesh file");
  }
  if (!outputs.empty() && mode < 0)
  {
    mode = 0;
  }
  if ((!png.empty() || !pngMetric.empty()) && !std::getenv("DISPLAY"))
  {
    return bad("--png and --png-metric need an X display: run under xvfb-run -a aqmesh ...");
  }
  if (!pngMetric.empty() && outputs.empty())
  {
    return bad("--png-metric needs an OUTPUT mesh file (the ellipses are drawn at its points)");
  }
  if (!tensors.empty() && !direction.empty())
  {
    return bad("--tensors and --direction exclude each other");
  }
  if (!hessian.empty() && (tensorsGiven || directionGiven))
  {
    return bad("--hessian excludes --tensors and --direction");
  }
  if (!hessian.empty() && (sizeGiven || aspectGiven || angleGiven))
  {
    return bad("--hessian excludes --size, --aspect and --angle (the sizes come from the "
               "Hessian; --min-size, --max-size and --max-aspect bound them)");
  }
  if (hessian.empty() && hessianOption)
  {
    return bad("--elements, --error-norm, --min-size, --max-size, --max-aspect and --gradation "
               "need --hessian");
  }
  // The STDThread backend is built into Debian's VTKs; Sequential is their default.
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(threads);

  const auto t0 = std::chrono::steady_clock::now();
  std::string error;
  vtkSmartPointer<vtkDataSet> data = Read(input, error);
  if (!data || !errors->Text.empty())
  {
    std::cerr << "aqmesh: " << (error.empty() ? Message(errors->Text) : error) << "\n";
    return 1;
  }

  // Runs a filter with its progress printed on stderr (--progress; by default on a terminal).
  const bool terminal = isatty(fileno(stderr)) != 0;
  auto updateWithProgress = [&](vtkAlgorithm* algorithm)
  {
    vtkNew<ProgressPrinter> printer;
    printer->Start(terminal, errors);
    if (progress == 1 || (progress < 0 && terminal))
    {
      algorithm->AddObserver(vtkCommand::ProgressEvent, printer);
    }
    algorithm->Update();
    printer->Finish();
  };

  // A metric from the solution's Hessian, on the input's points; the mesher reads it as a tensor.
  vtkNew<vtkHessianMetric> hessianMetric;
  if (!hessian.empty())
  {
    hessianMetric->SetInputData(data);
    for (const std::string& name : hessianArrays)
    {
      hessianMetric->AddSolutionArray(name.c_str());
    }
    hessianMetric->SetTargetElements(elements);
    hessianMetric->SetErrorNorm(errorNorm);
    hessianMetric->SetMinimumSize(minSize);
    hessianMetric->SetMaximumSize(maxSize);
    hessianMetric->SetMaximumAspectRatio(maxAspect);
    hessianMetric->SetGradation(gradation);
    updateWithProgress(hessianMetric);
    if (!errors->Text.empty())
    {
      std::cerr << "aqmesh: " << Message(errors->Text) << "\n";
      return 1;
    }
    data = hessianMetric->GetOutput();
    tensors = "Metric";
  }

  vtkSmartPointer<vtkAnisotropicMeshingBase> filter;
  vtkNew<vtkRectanglePacking> packingFilter;
  vtkNew<vtkAnisotropicQuadMesher> mesher;
  if (mode >= 0)
  {
    mesher->SetOutputMode(mode);
    mesher->SetOutputCellType(cellType);
    mesher->SetRegionArray(regions.empty() ? nullptr : regions.c_str());
    mesher->SetMergeScore(score);
    mesher->SetAugmentDepth(augment);
    mesher->SetValenceCost(valenceCost);
    mesher->SetRecutTriangles(recut);
    mesher->SetRepairDefects(repairDefects);
    mesher->SetAlignmentSweeps(alignment);
    mesher->SetSmoothingIterations(smoothing);
    mesher->SetSlideBoundary(slide);
    mesher->SetRepairEdgeLengths(repairLengths);
    mesher->SetRotatePoorQuads(rotate);
    mesher->SetRepairAlignment(repairAlignment);
    mesher->SetGlobalAlignment(globalAlignment);
    mesher->SetAlignmentPolish(polish);
    mesher->SetGlobalAlignmentMaxNodes(globalMaxNodes);
    mesher->SetGlobalAlignmentWindowRings(globalWindow);
    filter = mesher.GetPointer();
  }
  else
  {
    filter = packingFilter.GetPointer();
  }
  filter->SetInputData(data);
  if (!periodic.empty())
  {
    filter->SetPeriodicTranslation1(periodic[0].data());
  }
  if (periodic.size() > 1)
  {
    filter->SetPeriodicTranslation2(periodic[1].data());
  }
  filter->SetPeriodicRotation(rotation.data());
  double number = 0.0;
  if (!tensors.empty())
  {
    filter->SetMetricMode(vtkAnisotropicMeshingBase::TENSOR);
    filter->SetTensorArray(tensors.c_str());
  }
  else if (!direction.empty())
  {
    filter->SetMetricMode(vtkAnisotropicMeshingBase::DIRECTION_SIZE_ASPECT);
    filter->SetDirectionArray(direction.c_str());
  }
  if (!size.empty())
  {
    if (ParseNumber(size, number))
    {
      if (!(number > 0))
      {
        std::cerr << "aqmesh: the size must be positive (got " << size << ")\n";
        return 1;
      }
      filter->SetUniformSize(number);
    }
    else if (!direction.empty())
    {
      filter->SetSizeArray(size.c_str());
    }
    else
    {
      return bad("--size NAME needs --direction; give a number for a uniform metric");
    }
  }
  if (!aspect.empty())
  {
    if (ParseNumber(aspect, number))
    {
      if (!(number >= 1))
      {
        std::cerr << "aqmesh: the aspect ratio must be at least 1 (got " << aspect << ")\n";
        return 1;
      }
      filter->SetUniformAspectRatio(number);
    }
    else if (!direction.empty())
    {
      filter->SetAspectRatioArray(aspect.c_str());
    }
    else
    {
      return bad("--aspect NAME needs --direction; give a number for a uniform metric");
    }
  }
  filter->SetUniformAngle(angle);
  filter->SetSizeScale(sizeScale);
  filter->SetFeatureAngle(featureAngle);
  filter->SetMaximumBoundaryTurn(maxTurn);
  filter->SetBoundarySagittaRatio(sagittaRatio);
  filter->SetOrientIsotropicRegions(crossField);
  filter->SetInterpolateScatteredMetric(interpolateScattered);
  filter->SetSeed(seed);
  filter->SetMaximumNumberOfIterations(maxIterations);
  filter->SetMaximumNumberOfNodes(static_cast<vtkIdType>(maxNodes));
  filter->SetInitialConfiguration(initial);
  updateWithProgress(filter);
  vtkPolyData* packedCells = mode >= 0 ? mesher->GetPackedCells() : packingFilter->GetOutput();
  // The warnings first, on failure too (the metric's turn, said before the meshing, can tell why it
  // failed).
  for (const std::string& warning : errors->Warnings)
  {
    std::cerr << "aqmesh: warning: " << Message(warning) << "\n";
  }
  if (!errors->Text.empty() || packedCells->GetNumberOfPoints() == 0)
  {
    const std::string msg = Message(errors->Text);
    std::cerr << "aqmesh: " << (msg.empty() ? "meshing produced nothing" : msg) << "\n";
    return 1;
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Write to temporary names and rename, so that a failure never leaves a half-written file.
  std::vector<std::string> written;
  auto fail = [&](const std::string& what)
  {
    for (const auto& f : written)
    {
      std::remove(f.c_str());
    }
    const std::string why = Message(errors->Text);
    std::cerr << "aqmesh: cannot write '" << what << "'" << (why.empty() ? "" : ": " + why) << "\n";
    return 1;
  };
  for (const auto& output : outputs)
  {
    if (EndsWith(output, ".msh"))
    {
      // The Gmsh writer writes OUTPUT.part and renames it itself.
      vtkNew<vtkGmshMeshWriter> w;
      w->SetInputData(mesher->GetOutput());
      w->SetFileName(output.c_str());
      if (!w->Write())
      {
        return fail(output);
      }
      written.push_back(output);
      continue;
    }
    const std::string tmp = output + ".part";
    bool ok = false;
    if (EndsWith(output, ".vtu"))
    {
      vtkNew<vtkXMLUnstructuredGridWriter> w;
      w->SetInputData(mesher->GetOutput());
      w->SetFileName(tmp.c_str());
      w->SetDataModeToAppended();
      ok = w->Write() != 0;
    }
    else
    {
      vtkNew<vtkUnstructuredGridWriter> w;
      w->SetInputData(mesher->GetOutput());
      w->SetFileName(tmp.c_str());
      w->SetFileTypeToBinary();
      ok = w->Write() != 0;
    }
    if (!ok || std::rename(tmp.c_str(), output.c_str()) != 0)
    {
      std::remove(tmp.c_str());
      return fail(output);
    }
    written.push_back(output);
  }
  if (!packed.empty())
  {
    const std::string tmp = packed + ".part";
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(packedCells);
    writer->SetFileName(tmp.c_str());
    writer->SetDataModeToAppended();
    if (!writer->Write() || std::rename(tmp.c_str(), packed.c_str()) != 0)
    {
      std::remove(tmp.c_str());
      return fail(packed);
    }
    written.push_back(packed);
  }
  // The domain as the filter read it (it was read without error there), for the pictures.
  const vtkSmartPointer<vtkPolyData> domain =
    png.empty() && pngMetric.empty() ? nullptr : aqm::AsPolyData(data);
  if (!png.empty())
  {
    auto window = mode >= 0 ? aqm::MakeMeshView(domain, mesher->GetOutput(), 800, 800)
                            : aqm::MakePackingView(domain, packedCells, 800, 800);
    if (!aqm::WritePNG(window, png))
    {
      return fail(png);
    }
  }
  if (!pngMetric.empty())
  {
    auto window = aqm::MakeMetricView(domain, mesher->GetOutput(), 800, 800);
    if (!aqm::WritePNG(window, pngMetric))
    {
      return fail(pngMetric);
    }
  }
  if (stats)
  {
    auto field = [](vtkDataObject* d, const char* name) -> std::string
    {
      auto* a = vtkStringArray::SafeDownCast(d->GetFieldData()->GetAbstractArray(name));
      return a ? a->GetValue(0) : "{}";
    };
    std::ostringstream o;
    o << "{";
    if (!hessian.empty())
    {
      o << "\"HessianMetric\": " << field(hessianMetric->GetOutput(), "HessianMetric") << ", ";
    }
    o << "\"Packing\": " << field(packedCells, "PackingStatistics")
      << ", \"CurvatureLimit\": " << field(packedCells, "CurvatureLimit")
      << ", \"CrossField\": " << field(packedCells, "CrossField")
      << ", \"MetricTurn\": " << field(packedCells, "MetricTurn");
    if (mode >= 0)
    {
      o << ", \"Mesh\": " << field(mesher->GetOutput(), "MeshQuality") << ", \"Validity\": \""
        << field(mesher->GetOutput(), "MeshValidity")
        << "\", \"Timings\": " << field(mesher->GetOutput(), "Timings")
        << ", \"GlobalAlignment\": " << field(mesher->GetOutput(), "GlobalAlignment")
        << ", \"CleanUp\": " << field(mesher->GetOutput(), "CleanUp")
        << ", \"DefectRepair\": " << field(mesher->GetOutput(), "DefectRepair")
        << ", \"BoundaryCurves\": " << field(mesher->GetOutput(), "BoundaryCurves");
      if (!periodic.empty() || rotation[2] != 0.0)
      {
        o << ", \"Periodic\": " << field(mesher->GetOutput(), "Periodic");
      }
    }
    o << ", \"Seconds\": " << seconds
      << ", \"Threads\": " << vtkSMPTools::GetEstimatedNumberOfThreads() << "}";
    std::cout << o.str() << "\n";
  }
  return 0;
}
