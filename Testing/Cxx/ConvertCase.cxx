// Test helper: writes a bundled .vtp case as .vtu (XML unstructured grid) and as legacy .vtk, so
// that the command line's readers of those formats are tested on the same data.
//
// Usage: ConvertCase IN.vtp OUT.vtu OUT.vtk
#include "vtkAppendFilter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    return 2;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  if (reader->GetOutput()->GetNumberOfCells() == 0)
  {
    return 1;
  }
  vtkNew<vtkAppendFilter> toGrid;
  toGrid->AddInputConnection(reader->GetOutputPort());
  vtkNew<vtkXMLUnstructuredGridWriter> vtu;
  vtu->SetInputConnection(toGrid->GetOutputPort());
  vtu->SetFileName(argv[2]);
  vtkNew<vtkPolyDataWriter> legacy;
  legacy->SetInputConnection(reader->GetOutputPort());
  legacy->SetFileName(argv[3]);
  return vtu->Write() && legacy->Write() ? 0 : 1;
}
