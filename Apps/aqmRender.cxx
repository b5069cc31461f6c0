#include "aqmRender.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataSet.h"
#include "vtkDataSetMapper.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cstdio>

namespace aqm
{
namespace
{
/// Margin around the domain: boundary cells stick out by half a cell.
constexpr double FrameMargin = 1.24;

void Unlit(vtkActor* a)
{
  a->GetProperty()->SetAmbient(1.0);
  a->GetProperty()->SetDiffuse(0.0);
}

/// A white renderer with the domain in light grey.
vtkSmartPointer<vtkRenderer> DomainRenderer(vtkPolyData* domain)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkPolyDataMapper> domainMapper;
  domainMapper->SetInputData(domain);
  domainMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> domainActor;
  domainActor->SetMapper(domainMapper);
  domainActor->GetProperty()->SetColor(0.85, 0.85, 0.85);
  domainActor->GetProperty()->SetLineWidth(2.0);
  Unlit(domainActor);
  renderer->AddActor(domainActor);
  return renderer;
}

/// A fixed parallel camera fitted to the domain's bounds, in an offscreen window.
vtkSmartPointer<vtkRenderWindow> Frame(
  vtkRenderer* renderer, vtkPolyData* domain, int width, int height)
{
  double b[6];
  domain->GetBounds(b);
  const double cx = 0.5 * (b[0] + b[1]), cy = 0.5 * (b[2] + b[3]);
  const double aspect = static_cast<double>(width) / height;
  const double half = std::max(0.5 * (b[3] - b[2]), 0.5 * (b[1] - b[0]) / aspect);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(cx, cy, b[4]);
  camera->SetPosition(cx, cy, b[4] + 10.0 * half);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(FrameMargin * half);
  renderer->ResetCameraClippingRange();
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  return window;
}
}

vtkSmartPointer<vtkRenderWindow> MakePackingView(
  vtkPolyData* domain, vtkPolyData* packing, int width, int height)
{
  auto renderer = DomainRenderer(domain);
  vtkNew<vtkLookupTable> kinds;
  kinds->SetNumberOfTableValues(3);
  kinds->SetTableValue(0, 0.85, 0.1, 0.1);
  kinds->SetTableValue(1, 0.1, 0.55, 0.1);
  kinds->SetTableValue(2, 0.1, 0.2, 0.8);
  kinds->SetTableRange(0, 2);
  kinds->Build();
  vtkNew<vtkPolyDataMapper> cellsMapper;
  cellsMapper->SetInputData(packing);
  cellsMapper->SetScalarModeToUsePointFieldData();
  cellsMapper->SelectColorArray("Kind");
  cellsMapper->SetLookupTable(kinds);
  cellsMapper->UseLookupTableScalarRangeOn();
  vtkNew<vtkActor> cells;
  cells->SetMapper(cellsMapper);
  cells->GetProperty()->SetRepresentationToWireframe();
  cells->GetProperty()->SetLineWidth(1.5);
  cells->GetProperty()->SetPointSize(4);
  Unlit(cells);
  renderer->AddActor(cells);
  return Frame(renderer, domain, width, height);
}

vtkSmartPointer<vtkRenderWindow> MakeMeshView(
  vtkPolyData* domain, vtkDataSet* mesh, int width, int height)
{
  auto renderer = DomainRenderer(domain);
  vtkNew<vtkDataSetMapper> meshMapper;
  meshMapper->SetInputData(mesh);
  meshMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> meshActor;
  meshActor->SetMapper(meshMapper);
  meshActor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  meshActor->GetProperty()->EdgeVisibilityOn();
  meshActor->GetProperty()->SetEdgeColor(0.1, 0.2, 0.6);
  meshActor->GetProperty()->SetLineWidth(1.0);
  meshActor->SetPosition(0, 0, 1e-3 * domain->GetLength());
  Unlit(meshActor);
  renderer->AddActor(meshActor);
  return Frame(renderer, domain, width, height);
}

bool WritePNG(vtkRenderWindow* window, const std::string& path)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  const std::string tmp = path + ".part";
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(tmp.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0 || std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}
}
