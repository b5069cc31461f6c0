// The bundled cases (Data/*.vtp, see Data/README.md) and how their metric is read: shared by the
// tests and the benchmarks, so that both run exactly the same inputs.
#ifndef aqmBundledCases_h
#define aqmBundledCases_h

#include "aqmVTKInput.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aqmcases
{
struct BundledCase
{
  const char* File;
  int Mode; ///< 1: the tensor array "Metric"; 2: direction "X2", size "BaseSize", aspect
            ///< "AspectRatio"
};

/// The five cases of issue 2, in a fixed order.
constexpr BundledCase Cases[] = { { "fig10_disk.vtp", 2 }, { "fig11_domain.vtp", 2 },
  { "rect30.vtp", 1 }, { "boundary_layer.vtp", 1 }, { "holes_reentrant.vtp", 2 } };

/// The cases of the quad mesher (issue 3): those five, a thin anisotropic band (a shock), a
/// wall-resolved layer around a cylinder (aspect ratio 50 on a curved wall), one around an
/// airfoil (aspect ratio 40, a sharp trailing edge), a backward-facing step with a layer on each
/// wall (aspect ratio 20, the layers' metrics intersected, a re-entrant right angle) and a
/// backward-facing ramp of 45 degrees with the same layers (an oblique wall, a corner of 45
/// degrees that the layer wraps around).
constexpr BundledCase MesherCases[] = { { "fig10_disk.vtp", 2 }, { "fig11_domain.vtp", 2 },
  { "rect30.vtp", 1 }, { "boundary_layer.vtp", 1 }, { "holes_reentrant.vtp", 2 },
  { "shock_band.vtp", 2 }, { "cylinder_layer.vtp", 2 }, { "airfoil_layer.vtp", 2 },
  { "step_layers.vtp", 1 }, { "ramp_layers.vtp", 1 } };

/// The law of front_solution.vtp's point array "u" (make_cases.py's front_law): a front along
/// y = 0.5 + 0.15 sin(2 pi x), of width about 0.1.
inline double FrontLaw(double x, double y)
{
  return std::tanh(10.0 * (y - 0.5 - 0.15 * std::sin(2.0 * M_PI * x)));
}

/// The metric options that read a bundled case's arrays in `mode`.
inline aqm::MetricOptions Options(int mode)
{
  aqm::MetricOptions mo;
  mo.Mode = mode;
  mo.TensorArray = "Metric";
  mo.DirectionArray = "X2";
  mo.SizeArray = "BaseSize";
  mo.AspectRatioArray = "AspectRatio";
  return mo;
}

/// Reads DATA_DIR/file and converts it to the core's problem (throws on a missing file), every
/// size multiplied by `sizeScale`, the metric limited along curved walls by `sagittaRatio`
/// (aqmCurvatureLimit.h; 0: not limited), its isotropic regions oriented by a cross field unless
/// `orient` is false (aqmCrossField.h).
inline aqm::Problem Read(const std::string& dataDir, const char* file, int mode,
  double sizeScale = 1.0, double sagittaRatio = aqm::MetricOptions().SagittaRatio,
  bool orient = true)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  const std::string path = dataDir + "/" + file;
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error("cannot read " + path);
  }
  aqm::MetricOptions options = Options(mode);
  options.SizeScale = sizeScale;
  options.SagittaRatio = sagittaRatio;
  options.OrientIsotropic = orient;
  return aqm::ReadProblem(reader->GetOutput(), options);
}
}

#endif
