// Speed and memory of the mesher on strongly graded metrics. Not a test: it prints figures.
//
//   BenchmarkGraded DATA_DIR [--grading 0.02,0.005]
//
// A unit square refined towards its corner (0, 0): isotropic size h = 1e-5 + g r at distance r,
// the metric given as a tensor on a background mesh graded the same way (81 x 81 points at
// ((i/80)^2, (j/80)^2), two triangles per cell), so that the packing's neighbour grid, the
// background mesh's bins and the boundary's raster all see sizes varying by 1000 and more. Each
// row is run end to end through vtkAnisotropicQuadMesher, as a user runs it, in its own process
// (peak: that process's maximum resident set), side by side with the same square at a uniform
// size giving about as many quads (on a uniform background mesh); last, the bundled airfoil (a
// wall-resolved layer whose background mesh and wall are finely drawn near the wall only).
#include "aqmBenchmark.h"

#include "vtkAnisotropicQuadMesher.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// The graded square, its metric 1 / h^2 (isotropic) at each background point; grading 0: a
/// uniform size h0 on a uniform background mesh instead.
vtkSmartPointer<vtkPolyData> Square(double h0, double grading)
{
  const double power = grading > 0.0 ? 2.0 : 1.0;
  const int n = 80;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> metric;
  metric->SetName("Metric");
  metric->SetNumberOfComponents(9);
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double x = std::pow(static_cast<double>(i) / n, power);
      const double y = std::pow(static_cast<double>(j) / n, power);
      points->InsertNextPoint(x, y, 0.0);
      const double h = h0 + grading * std::hypot(x, y), m = 1.0 / (h * h);
      const double t[9] = { m, 0, 0, 0, m, 0, 0, 0, 1 };
      metric->InsertNextTuple(t);
    }
  }
  vtkNew<vtkCellArray> cells;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      const vtkIdType t1[3] = { a, b, c }, t2[3] = { a, c, d };
      cells->InsertNextCell(3, t1);
      cells->InsertNextCell(3, t2);
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(cells);
  pd->GetPointData()->AddArray(metric);
  return pd;
}

/// One run: "| case | quads | total s | quads/s | peak MB | seconds per stage |".
std::string Run(const std::string& name, vtkPolyData* input)
{
  vtkNew<vtkAnisotropicQuadMesher> mesher;
  mesher->SetInputData(input);
  mesher->SetMetricMode(vtkAnisotropicQuadMesher::TENSOR);
  mesher->SetTensorArray("Metric");
  const auto t0 = std::chrono::steady_clock::now();
  mesher->Update();
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  auto* timings = vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("Timings"));
  char row[4096];
  std::snprintf(row, sizeof(row), "| %s | %lld | %.2f | %.0f | %.0f | %s |", name.c_str(),
    static_cast<long long>(mesh->GetNumberOfCells()), total, mesh->GetNumberOfCells() / total,
    u.ru_maxrss / 1024.0, timings ? timings->GetValue(0).c_str() : "(no timings: failed)");
  return row;
}

/// A child's row, or a row saying it failed (a crash leaves none).
std::string Row(const std::string& name, const std::string& row)
{
  return row.empty() ? "| " + name + " | (failed: no row) | | | | |" : row;
}

/// Quads of a run's row (its second column).
long long QuadsOf(const std::string& row)
{
  const size_t bar = row.find('|', 1);
  return bar == std::string::npos ? 0 : std::atoll(row.c_str() + bar + 1);
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: BenchmarkGraded DATA_DIR [--grading G1,G2,...]\n");
    return 2;
  }
  std::vector<double> gradings{ 0.02, 0.005 };
  if (argc >= 4 && std::string(argv[2]) == "--grading")
  {
    gradings.clear();
    std::stringstream list(argv[3]);
    for (std::string item; std::getline(list, item, ',');)
    {
      char* end = nullptr;
      const double g = std::strtod(item.c_str(), &end);
      // Below 1e-3 the square would need tens of millions of quads.
      if (end == item.c_str() || *end != '\0' || !(g >= 1e-3 && g <= 10.0))
      {
        std::fprintf(stderr, "BenchmarkGraded: --grading takes numbers in [0.001, 10], got '%s'\n",
          item.c_str());
        return 2;
      }
      gradings.push_back(g);
    }
  }
  else if (argc != 2)
  {
    std::fprintf(stderr, "usage: BenchmarkGraded DATA_DIR [--grading G1,G2,...]\n");
    return 2;
  }
  vtkSMPTools::SetBackend("STDThread");
  std::printf("## Graded metrics, end to end through vtkAnisotropicQuadMesher, %d threads\n\n",
    vtkSMPTools::GetEstimatedNumberOfThreads());
  std::printf("| case | quads | total s | quads/s | peak MB | seconds per stage |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (double g : gradings)
  {
    char name[128];
    std::snprintf(name, sizeof(name), "square, size 1e-5 + %g r from a corner", g);
    const std::string graded = aqmbench::InChild([&] { return Run(name, Square(1e-5, g)); });
    std::printf("%s\n", graded.c_str());
    std::fflush(stdout);
    // The same square at the uniform size that gives as many quads (one per h^2).
    const long long quads = QuadsOf(graded);
    if (quads > 0)
    {
      const double h = 1.0 / std::sqrt(static_cast<double>(quads));
      std::snprintf(name, sizeof(name), "square, uniform size %.3g (as many quads)", h);
      std::printf(
        "%s\n", Row(name, aqmbench::InChild([&] { return Run(name, Square(h, 0.0)); })).c_str());
      std::fflush(stdout);
    }
  }
  const std::string airfoil = std::string(argv[1]) + "/airfoil_layer.vtp";
  const std::string row = aqmbench::InChild(
    [&]
    {
      vtkNew<vtkXMLPolyDataReader> reader;
      reader->SetFileName(airfoil.c_str());
      reader->Update();
      return Run("airfoil_layer (bundled)", reader->GetOutput());
    });
  std::printf("%s\n", Row("airfoil_layer (bundled)", row).c_str());
  return 0;
}
