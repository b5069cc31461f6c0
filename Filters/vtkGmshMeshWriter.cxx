#include "vtkGmshMeshWriter.h"

#include "Core/aqmError.h"
#include "Core/aqmGmshWriter.h"
#include "aqmVTKInput.h"

#include "vtkDataSet.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <cstdio>
#include <fstream>
#include <string>

vtkStandardNewMacro(vtkGmshMeshWriter);

vtkGmshMeshWriter::vtkGmshMeshWriter() = default;

vtkGmshMeshWriter::~vtkGmshMeshWriter()
{
  this->SetFileName(nullptr);
}

int vtkGmshMeshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkGmshMeshWriter::Write()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  const int ok = this->Superclass::Write();
  return ok && this->GetErrorCode() == vtkErrorCode::NoError ? 1 : 0;
}

void vtkGmshMeshWriter::WriteData()
{
  if (!this->FileName || !*this->FileName)
  {
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    vtkErrorMacro(<< "no FileName to write the Gmsh mesh to");
    return;
  }
  vtkDataSet* input = vtkDataSet::SafeDownCast(this->GetInput());
  if (!input)
  {
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    vtkErrorMacro(<< "the input is not a vtkDataSet");
    return;
  }
  const std::string target = this->FileName;
  const std::string part = target + ".part";
  aqm::PlanarCellMesh mesh;
  try
  {
    mesh = aqm::ToPlanarCellMesh(input);
  }
  catch (const std::exception& e)
  {
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    vtkErrorMacro(<< e.what());
    return;
  }
  std::ofstream out(part, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!out)
  {
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    vtkErrorMacro(<< "cannot open '" << part << "' for writing");
    return;
  }
  try
  {
    aqm::WriteGmsh(mesh, out);
  }
  catch (const std::exception& e)
  {
    out.close();
    std::remove(part.c_str());
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    vtkErrorMacro(<< e.what());
    return;
  }
  out.close();
  if (!out)
  {
    std::remove(part.c_str());
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    vtkErrorMacro(<< "cannot write '" << part << "' (disk full?)");
    return;
  }
  if (std::rename(part.c_str(), target.c_str()) != 0)
  {
    std::remove(part.c_str());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    vtkErrorMacro(<< "cannot rename '" << part << "' to '" << target << "'");
  }
}

void vtkGmshMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
