// Baseline-image comparison for the rendering tests: renders a window offscreen, compares it with
// Testing/Baseline/<name>.png through vtkImageDifference, and writes the rendered image (and the
// difference, on failure) to the output directory for review.
#ifndef aqmImageTest_h
#define aqmImageTest_h

#include "vtkImageData.h"
#include "vtkImageDifference.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkWindowToImageFilter.h"

#include <fstream>
#include <iostream>
#include <string>

namespace aqmtest
{
/// Returns true when the image matches the baseline within `threshold` (vtkImageDifference's
/// thresholded error, summed over pixels, without shifts; llvmpipe differences stay far below the
/// default).
inline bool CompareWithBaseline(vtkRenderWindow* window, const std::string& baselineDir,
  const std::string& outDir, const std::string& name, double threshold = 15.0)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  const std::string rendered = outDir + "/" + name + ".png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(rendered.c_str());
  writer->Write();
  const std::string baseline = baselineDir + "/" + name + ".png";
  if (!std::ifstream(baseline).good())
  {
    std::cerr << "no baseline " << baseline << "; the rendered image is " << rendered << "\n";
    return false;
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  reader->Update();
  int d0[3], d1[3];
  reader->GetOutput()->GetDimensions(d0);
  grab->GetOutput()->GetDimensions(d1);
  if (d0[0] != d1[0] || d0[1] != d1[1])
  {
    std::cerr << "image size " << d1[0] << "x" << d1[1] << " differs from the baseline's " << d0[0]
              << "x" << d0[1] << "\n";
    return false;
  }
  vtkNew<vtkImageDifference> diff;
  diff->SetInputConnection(grab->GetOutputPort());
  diff->SetImageConnection(reader->GetOutputPort());
  // No one-pixel shifts: with them, a mesh image whose lines moved by a pixel or two everywhere
  // (fig10's all-quad mesh after a change of the matching, 12834 pixels different) still matched.
  diff->AllowShiftOff();
  diff->Update();
  const double error = diff->GetThresholdedError();
  std::cout << name << ": thresholded image error " << error << " (limit " << threshold << ")\n";
  if (error > threshold)
  {
    vtkNew<vtkPNGWriter> dw;
    dw->SetInputConnection(diff->GetOutputPort());
    const std::string d = outDir + "/" + name + ".diff.png";
    dw->SetFileName(d.c_str());
    dw->Write();
    std::cerr << "image differs from " << baseline << "; see " << rendered << " and " << d << "\n";
    return false;
  }
  return true;
}
}

#endif
