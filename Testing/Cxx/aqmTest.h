// Small helpers shared by the C++ tests: a CHECK that reports and counts, readers for the bundled
// cases, an observer that captures a filter's error message, and a seeded generator.
#ifndef aqmTest_h
#define aqmTest_h

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataReader.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace aqmtest
{
inline int& Failures()
{
  static int n = 0;
  return n;
}

#define AQM_CHECK(cond, what)                                                                      \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::cerr << "FAIL " << __FILE__ << ":" << __LINE__ << ": " << what << "  [" #cond "]\n";    \
      ++aqmtest::Failures();                                                                       \
    }                                                                                              \
  } while (0)

/// The edges of an input's boundary as point id pairs (smaller first): its polygons' edges used
/// by one polygon, and its lines' segments.
inline std::vector<std::pair<vtkIdType, vtkIdType>> BoundarySegments(vtkPolyData* input)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    input->GetCellPoints(c, n, ids);
    const bool ring = input->GetCellType(c) != VTK_LINE && input->GetCellType(c) != VTK_POLY_LINE;
    for (vtkIdType k = 0; k < (ring ? n : n - 1); ++k)
    {
      ++uses[{ std::min(ids[k], ids[(k + 1) % n]), std::max(ids[k], ids[(k + 1) % n]) }];
    }
  }
  std::vector<std::pair<vtkIdType, vtkIdType>> segments;
  for (const auto& [e, n] : uses)
  {
    if (n == 1)
    {
      segments.push_back(e);
    }
  }
  return segments;
}

inline vtkSmartPointer<vtkPolyData> ReadCase(const std::string& dataDir, const std::string& name)
{
  vtkNew<vtkXMLPolyDataReader> r;
  const std::string path = dataDir + "/" + name;
  r->SetFileName(path.c_str());
  r->Update();
  vtkSmartPointer<vtkPolyData> pd = r->GetOutput();
  if (!pd || pd->GetNumberOfPoints() == 0)
  {
    std::cerr << "cannot read " << path << "\n";
    std::exit(2);
  }
  return pd;
}

/// A polydata from points and cells; `lines` cells are polylines, `polys` polygons.
inline vtkSmartPointer<vtkPolyData> MakePolyData(const std::vector<std::array<double, 3>>& pts,
  const std::vector<std::vector<vtkIdType>>& polys,
  const std::vector<std::vector<vtkIdType>>& lines)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  for (const auto& x : pts)
  {
    p->InsertNextPoint(x.data());
  }
  pd->SetPoints(p);
  vtkNew<vtkCellArray> cp, cl;
  for (const auto& c : polys)
  {
    cp->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  }
  for (const auto& c : lines)
  {
    cl->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  }
  pd->SetPolys(cp);
  pd->SetLines(cl);
  return pd;
}

/// Captures the error events of a vtkObject (so that expected errors do not reach the output window
/// as failures, and their text can be checked).
class ErrorCapture
{
public:
  explicit ErrorCapture(vtkObject* o)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long event, void* cd, void* data)
      {
        auto* self = static_cast<ErrorCapture*>(cd);
        self->Text += data ? static_cast<const char*>(data) : "";
        ++self->Count;
        self->Warnings += event == vtkCommand::WarningEvent;
      });
    o->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    o->AddObserver(vtkCommand::WarningEvent, this->Callback);
  }
  std::string Text;
  int Count = 0;    ///< errors and warnings
  int Warnings = 0; ///< warnings alone

private:
  vtkNew<vtkCallbackCommand> Callback;
};

/// The first value of a string array in o's field data ("" when there is none): the filters'
/// JSON summaries.
inline std::string FieldString(vtkDataObject* o, const char* name)
{
  auto* a = vtkStringArray::SafeDownCast(o->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : std::string();
}

/// Whether two meshes have the same numbers of points and cells and the same points, bit for bit
/// (the same mesh twice: determinism).
inline bool SamePoints(vtkDataSet* a, vtkDataSet* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> x, y;
    a->GetPoint(i, x.data());
    b->GetPoint(i, y.data());
    if (x != y)
    {
      return false;
    }
  }
  return true;
}

/// True when a mesher output's "MeshValidity" text reports no invalid element, edge or node.
inline bool IsValidMesh(const std::string& validity)
{
  return validity.find(" elements, 0 not strictly convex, 0 non-manifold edges, 0 misoriented "
                       "edges, 0 boundary nodes off the input boundary, 0 missing corners") !=
    std::string::npos;
}

/// The number after "key": in a JSON summary (NaN when the key is absent).
inline double JsonNumber(const std::string& json, const std::string& key)
{
  const size_t at = json.find("\"" + key + "\": ");
  return at == std::string::npos ? std::nan("")
                                 : std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

/// Uniform numbers from the generator's raw output (std's distributions differ between standard
/// libraries; these do not), for the randomized tests.
struct Random
{
  explicit Random(uint64_t seed)
    : Engine(seed)
  {
  }
  double Uniform(double a, double b)
  {
    return a + (b - a) * (static_cast<double>(this->Engine() >> 11) * 0x1.0p-53);
  }
  int Integer(int a, int b) { return a + static_cast<int>(this->Uniform(0.0, b - a + 1 - 1e-9)); }
  std::mt19937_64 Engine;
};

inline int Finish(const char* name)
{
  if (Failures() == 0)
  {
    std::cout << name << ": all checks passed\n";
    return 0;
  }
  std::cerr << name << ": " << Failures() << " check(s) failed\n";
  return 1;
}
}

#endif
