// Progress and abort, as ParaView uses them: the mesher reports every stage by name, with progress
// from the main thread that never goes back, within the packing and the smoothing too; an abort
// requested from a progress observer (ParaView's Abort button does the same) stops the work and
// leaves both outputs empty without an error; the next run, without abort, gives the mesh. The
// same for vtkRectanglePacking and vtkHessianMetric.
#include "aqmTest.h"
#include "vtkAnisotropicQuadMesher.h"
#include "vtkHessianMetric.h"
#include "vtkRectanglePacking.h"

#include "vtkCallbackCommand.h"
#include "vtkFieldData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <set>
#include <thread>
#include <vector>

namespace
{
struct Record
{
  std::vector<double> Values;
  std::vector<std::string> Texts;
  double AbortAbove = 2.0; ///< abort once progress exceeds this
  bool OffMainThread = false;
  std::thread::id Main = std::this_thread::get_id();
};

void OnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* r = static_cast<Record*>(clientData);
  auto* algorithm = static_cast<vtkAlgorithm*>(caller);
  const double p = *static_cast<double*>(callData);
  r->Values.push_back(p);
  r->Texts.push_back(algorithm->GetProgressText() ? algorithm->GetProgressText() : "");
  r->OffMainThread = r->OffMainThread || std::this_thread::get_id() != r->Main;
  if (p > r->AbortAbove)
  {
    algorithm->AbortExecuteOn();
  }
}

/// Runs `algorithm` with a progress observer; returns what it saw.
Record Run(vtkAlgorithm* algorithm, double abortAbove, std::string& errors)
{
  Record r;
  r.AbortAbove = abortAbove;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(OnProgress);
  cb->SetClientData(&r);
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ProgressEvent, cb);
  aqmtest::ErrorCapture capture(algorithm);
  algorithm->AbortExecuteOff();
  algorithm->Modified();
  algorithm->Update();
  algorithm->RemoveObserver(tag);
  errors = capture.Text;
  return r;
}

bool Monotonic(const std::vector<double>& v)
{
  for (size_t i = 1; i < v.size(); ++i)
  {
    if (v[i] < v[i - 1])
    {
      return false;
    }
  }
  return true;
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestProgressAbort DATA_DIR\n";
    return 2;
  }
  // Real threads (Debian's ParaView VTK defaults to Sequential): the progress must still come from
  // the calling thread only.
  vtkSMPTools::SetBackend("STDThread");
  vtkSmartPointer<vtkPolyData> pd = aqmtest::ReadCase(argv[1], "fig11_domain.vtp");
  vtkNew<vtkAnisotropicQuadMesher> mesher;
  mesher->SetInputData(pd);
  mesher->SetMetricMode(vtkAnisotropicQuadMesher::DIRECTION_SIZE_ASPECT);
  mesher->SetDirectionArray("X2");
  mesher->SetSizeArray("BaseSize");
  mesher->SetAspectRatioArray("AspectRatio");

  // A full run: every stage named, progress monotonic, several reports inside the packing.
  std::string errors;
  Record full = Run(mesher, 2.0, errors);
  const vtkIdType quads = mesher->GetOutput()->GetNumberOfCells();
  std::set<std::string> stages(full.Texts.begin(), full.Texts.end());
  size_t inPacking = 0;
  for (const std::string& t : full.Texts)
  {
    inPacking += t == "Packing rectangular cells";
  }
  std::cout << "full run: " << full.Values.size() << " progress events (" << inPacking
            << " in the packing), " << stages.size() << " stages, " << quads << " quads\n";
  for (const char* stage :
    { "Reading the domain and the metric", "Packing rectangular cells", "Triangulating the nodes",
      "Merging triangles into quads", "Splitting into quads", "Smoothing the quads",
      "Checking the mesh", "Measuring the mesh and building the outputs" })
  {
    AQM_CHECK(stages.count(stage) == 1, "the stage '" << stage << "' is reported");
  }
  AQM_CHECK(inPacking >= 5, "progress within the packing: " << inPacking << " reports");
  AQM_CHECK(Monotonic(full.Values), "progress never goes back");
  AQM_CHECK(!full.Values.empty() && full.Values.back() == 1.0, "progress ends at 1");
  AQM_CHECK(!full.OffMainThread, "progress is reported from the main thread only");
  AQM_CHECK(errors.empty() && quads > 100, "the full run meshes: " << errors);

  // Abort in the packing, then in the smoothing: no later stage runs, empty outputs, no error; then
  // a normal run.
  struct Abort
  {
    double At;
    const char* Stage;
    const char* NeverReached;
  };
  for (const Abort& a : { Abort{ 0.08, "Packing rectangular cells", "Triangulating the nodes" },
         Abort{ 0.82, "Smoothing the quads", "Checking the mesh" } })
  {
    Record aborted = Run(mesher, a.At, errors);
    std::set<std::string> seen(aborted.Texts.begin(), aborted.Texts.end());
    size_t inStage = 0;
    for (size_t i = 0; i < aborted.Values.size(); ++i)
    {
      inStage += aborted.Texts[i] == a.Stage && aborted.Values[i] > a.At;
    }
    std::cout << "abort above " << a.At << " (" << a.Stage << "): " << inStage
              << " progress event(s) after the request, "
              << mesher->GetOutput()->GetNumberOfPoints() << " points out\n";
    AQM_CHECK(seen.count(a.Stage) == 1 && seen.count(a.NeverReached) == 0,
      "the work stops in '" << a.Stage << "'");
    AQM_CHECK(inStage <= 2, "the abort is honoured at once: " << inStage << " events after it");
    AQM_CHECK(
      mesher->GetOutput()->GetNumberOfPoints() == 0 && mesher->GetOutput()->GetNumberOfCells() == 0,
      "an aborted run leaves the mesh empty");
    AQM_CHECK(mesher->GetPackedCells()->GetNumberOfPoints() == 0,
      "an aborted run leaves the packed cells empty");
    AQM_CHECK(errors.empty(), "an abort is not an error: " << errors);
  }
  Run(mesher, 2.0, errors);
  AQM_CHECK(mesher->GetOutput()->GetNumberOfCells() == quads,
    "after an abort, the next run gives the same mesh: "
      << mesher->GetOutput()->GetNumberOfCells());

  // The packing filter honours abort the same way.
  vtkNew<vtkRectanglePacking> packing;
  packing->SetInputData(pd);
  Record p = Run(packing, 0.1, errors);
  size_t late = 0;
  for (double v : p.Values)
  {
    late += v > 0.1 && v < 1.0;
  }
  AQM_CHECK(packing->GetOutput()->GetNumberOfPoints() == 0 && errors.empty(),
    "vtkRectanglePacking: an aborted run leaves an empty output, no error: " << errors);
  AQM_CHECK(late <= 1, "vtkRectanglePacking stops at once: " << late << " events after the abort");

  // The metric from a Hessian (two fields, the gradation): its stages named, monotonic, from the
  // main thread; an abort in the fits stops before the gradation, with an empty output and no
  // error; the next run gives the metric.
  vtkSmartPointer<vtkPolyData> front = aqmtest::ReadCase(argv[1], "front_solution.vtp");
  vtkNew<vtkHessianMetric> hessian;
  hessian->SetInputData(front);
  hessian->AddSolutionArray("u");
  hessian->AddSolutionArray("v");
  Record h = Run(hessian, 2.0, errors);
  std::set<std::string> hs(h.Texts.begin(), h.Texts.end());
  for (const char* stage : { "Reading the solution", "Fitting the solution's Hessians",
         "Intersecting the fields' Hessians", "Scaling the metric to the elements asked",
         "Grading the metric's sizes" })
  {
    AQM_CHECK(hs.count(stage) == 1, "vtkHessianMetric reports the stage '" << stage << "'");
  }
  AQM_CHECK(Monotonic(h.Values) && !h.Values.empty() && h.Values.back() == 1.0 &&
      !h.OffMainThread && errors.empty(),
    "vtkHessianMetric's progress: monotonic, to 1, from the main thread, no error: " << errors);
  const vtkIdType metricPoints = hessian->GetOutput()->GetNumberOfPoints();
  Record ha = Run(hessian, 0.04, errors);
  std::set<std::string> has(ha.Texts.begin(), ha.Texts.end());
  AQM_CHECK(hessian->GetOutput()->GetNumberOfPoints() == 0 && errors.empty() &&
      has.count("Grading the metric's sizes") == 0,
    "vtkHessianMetric: an abort in the fits stops there, an empty output, no error: " << errors);
  Run(hessian, 2.0, errors);
  AQM_CHECK(hessian->GetOutput()->GetNumberOfPoints() == metricPoints && metricPoints > 0,
    "vtkHessianMetric: after an abort, the next run gives the metric");
  return aqmtest::Finish("TestProgressAbort");
}
