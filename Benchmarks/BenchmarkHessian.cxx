// Speed and memory of the metric from a solution's Hessian (vtkHessianMetric's path: its input
// adapter, then aqm::HessianMetric), the step of an adaptation loop before the mesher: the bundled
// front's law on n x n grids of triangles (10k, 100k and 1M points by default), with and without
// the gradation. Prints, per run (each in its own process, so that its peak memory is its own):
// the points, the time of the input's conversion, of the fits and of the metric (its
// normalisation, the gradations included), points per second, the gradations run, the
// complexity reached and the peak resident memory (the input's polydata included).
//
// With --fields K (1 to 4), the fields u, then the front turned by 90 degrees, then a third
// (tanh(6 (x + y - 1)) + 0.3 x^2) and a fourth (sin 3x cos 2y), each a point array: the metric of
// several fields.
//
//   BenchmarkHessian [--sizes 100,316,1000] [--elements N] [--fields K]
//                                                   (N: 100000 and K: 1 by default)
#include "Core/aqmHessianMetric.h"
#include "aqmBenchmark.h"
#include "aqmBundledCases.h"
#include "aqmVTKInput.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
std::string Run(int n, double elements, double gradation, int fields)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> u[4];
  const char* names[4] = { "u", "v", "w", "q" };
  for (int k = 0; k < 4; ++k)
  {
    u[k]->SetName(names[k]);
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double x = i / (n - 1.0), y = j / (n - 1.0);
      points->InsertNextPoint(x, y, 0.0);
      u[0]->InsertNextValue(aqmcases::FrontLaw(x, y));
      if (fields > 1)
      {
        u[1]->InsertNextValue(aqmcases::FrontLaw(y, x));
      }
      if (fields > 2)
      {
        u[2]->InsertNextValue(std::tanh(6.0 * (x + y - 1.0)) + 0.3 * x * x);
      }
      if (fields > 3)
      {
        u[3]->InsertNextValue(std::sin(3.0 * x) * std::cos(2.0 * y));
      }
    }
  }
  vtkNew<vtkCellArray> cells;
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const vtkIdType a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      const vtkIdType t0[3] = { a, b, c }, t1[3] = { a, c, d };
      cells->InsertNextCell(3, t0);
      cells->InsertNextCell(3, t1);
    }
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(points);
  pd->SetPolys(cells);
  std::vector<std::string> chosen;
  for (int k = 0; k < fields; ++k)
  {
    pd->GetPointData()->AddArray(u[k]);
    chosen.emplace_back(names[k]);
  }
  // The filter's own path: the adapter, then the core (whose report has the stages' times).
  const auto t0 = std::chrono::steady_clock::now();
  const aqm::SampledField field = aqm::ToSampledField(pd, chosen);
  const double adapter =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  aqm::HessianMetricOptions options;
  options.TargetElements = elements;
  options.Gradation = gradation;
  aqm::HessianMetricReport report;
  const std::vector<aqm::Metric> m = aqm::HessianMetric(field, options, report);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double points_ = static_cast<double>(n) * n;
  char line[512];
  std::snprintf(line, sizeof(line), "%9.0f %9.1f %8.3f %8.3f %8.3f %8.3f %10.0f %6d %12.1f %8.1f\n",
    points_, gradation, adapter, report.RecoverySeconds, report.MetricSeconds, seconds,
    points_ / seconds, report.GradationSteps, report.Complexity, usage.ru_maxrss / 1024.0);
  return line;
}
}

int main(int argc, char* argv[])
{
  vtkSMPTools::SetBackend("STDThread");
  std::vector<int> sizes = { 100, 316, 1000 };
  double elements = 1e5;
  int fields = 1;
  for (int k = 1; k + 1 < argc; k += 2)
  {
    const std::string option = argv[k];
    if (option == "--sizes")
    {
      sizes.clear();
      std::stringstream ss(argv[k + 1]);
      std::string item;
      while (std::getline(ss, item, ','))
      {
        sizes.push_back(std::atoi(item.c_str()));
      }
    }
    else if (option == "--elements")
    {
      elements = std::atof(argv[k + 1]);
    }
    else if (option == "--fields")
    {
      fields = std::max(1, std::min(4, std::atoi(argv[k + 1])));
    }
  }
  std::cout << "vtkHessianMetric on the front's law, n x n points in triangles, " << fields
            << " field(s), " << elements << " elements asked, "
            << vtkSMPTools::GetEstimatedNumberOfThreads()
            << " threads (the fits in parallel, the gradation sequential)\n"
            << "   points gradation input(s)  fits(s) metric(s) total(s)   points/s  grads   "
               "complexity peak(MB)\n";
  for (const int n : sizes)
  {
    for (const double gradation : { 1.0, 1.3 })
    {
      std::cout << aqmbench::InChild([&] { return Run(n, elements, gradation, fields); })
                << std::flush;
    }
  }
  return 0;
}
