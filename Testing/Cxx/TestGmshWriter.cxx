// The Gmsh MSH 4.1 writer (Filters/Core/aqmGmshWriter.h, vtkGmshMeshWriter): a square with a
// square hole, built by hand, is written and parsed back here section by section (order, counts,
// tags, physical groups, one line element per boundary edge with the domain on its left, cells
// with their nodes and orientation as given, coordinates exact); bad input is an error that
// leaves no file and keeps an older file intact. The boundary curves (aqmBoundaryCurves.h) of the
// same mesh, found from its corners and written as curve groups, are checked side by side and
// edge by edge. Regions (a surface and a group per region, the interfaces as curves) on a grid with
// an island and a triple junction. Usage: TestGmshWriter OUTPUT_DIR
#include "aqmTest.h"

#include "Core/aqmBoundaryCurves.h"
#include "Core/aqmError.h"
#include "Core/aqmGmshWriter.h"
#include "aqmVTKInput.h"
#include "vtkGmshMeshWriter.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// The grid of N x N points (x = 1000 + 0.1 i, y = -5 + 0.3 j: coordinates that are not exact in
/// binary) with the middle 2 x 2 cells missing (a hole of 8 edges; the centre point is unused) and
/// the first cell split into two triangles: 31 quads and 2 triangles, counter-clockwise.
const int N = 7;
vtkSmartPointer<vtkUnstructuredGrid> HoleGrid()
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int j = 0; j < N; ++j)
  {
    for (int i = 0; i < N; ++i)
    {
      points->InsertNextPoint(1000.0 + 0.1 * i, -5.0 + 0.3 * j, 0.25);
    }
  }
  grid->SetPoints(points);
  for (int j = 0; j + 1 < N; ++j)
  {
    for (int i = 0; i + 1 < N; ++i)
    {
      if ((i == 2 || i == 3) && (j == 2 || j == 3))
      {
        continue;
      }
      const vtkIdType a = j * N + i;
      if (i == 0 && j == 0)
      {
        const vtkIdType t1[3] = { a, a + 1, a + N + 1 }, t2[3] = { a, a + N + 1, a + N };
        grid->InsertNextCell(VTK_TRIANGLE, 3, t1);
        grid->InsertNextCell(VTK_TRIANGLE, 3, t2);
        continue;
      }
      const vtkIdType q[4] = { a, a + 1, a + N + 1, a + N };
      grid->InsertNextCell(VTK_QUAD, 4, q);
    }
  }
  return grid;
}

/// The file as sections: name -> lines (without the $Name / $EndName lines), and their order.
struct MshFile
{
  std::vector<std::string> Order;
  std::map<std::string, std::vector<std::string>> Sections;
  bool Closed = true; ///< every $Name has its $EndName
};

MshFile ReadSections(const std::string& path)
{
  MshFile f;
  std::ifstream in(path);
  std::string line, open;
  while (std::getline(in, line))
  {
    if (open.empty())
    {
      if (line.size() > 1 && line[0] == '$')
      {
        open = line.substr(1);
        f.Order.push_back(open);
        f.Sections[open];
      }
    }
    else if (line == "$End" + open)
    {
      open.clear();
    }
    else
    {
      f.Sections[open].push_back(line);
    }
  }
  f.Closed = open.empty();
  return f;
}

/// Reads the whitespace-separated values of a section one after the other.
struct Tokens
{
  explicit Tokens(const std::vector<std::string>& lines)
  {
    for (const auto& l : lines)
    {
      this->All << l << '\n';
    }
  }
  long long Int()
  {
    long long v = -999999;
    this->All >> v;
    return v;
  }
  double Real()
  {
    double v = -999999;
    this->All >> v;
    return v;
  }
  std::string Word()
  {
    std::string v;
    this->All >> v;
    return v;
  }
  bool AtEnd()
  {
    std::string rest;
    return !(this->All >> rest);
  }
  std::stringstream All;
};

bool Exists(const std::string& path)
{
  return std::ifstream(path).good();
}

/// Writes `data` with vtkGmshMeshWriter; the returned error text is empty on success.
std::string WriteWithVTK(vtkDataObject* data, const std::string& path, int& result)
{
  vtkNew<vtkGmshMeshWriter> writer;
  aqmtest::ErrorCapture errors(writer);
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  result = writer->Write();
  return errors.Text;
}

/// The good mesh, written and parsed back.
void TestHoleGrid(const std::string& dir)
{
  auto grid = HoleGrid();
  const std::string path = dir + "/gmsh_hole.msh";
  std::remove(path.c_str());
  int ok = 0;
  const std::string errors = WriteWithVTK(grid, path, ok);
  AQM_CHECK(ok == 1 && errors.empty(), "the writer succeeds: " << errors);
  AQM_CHECK(!Exists(path + ".part"), "no temporary file left");
  const MshFile f = ReadSections(path);
  const std::vector<std::string> order = { "MeshFormat", "PhysicalNames", "Entities", "Nodes",
    "Elements" };
  AQM_CHECK(f.Order == order && f.Closed, "sections in the order of the format, each closed");
  if (f.Order != order)
  {
    return;
  }
  AQM_CHECK(f.Sections.at("MeshFormat") == std::vector<std::string>{ "4.1 0 8" }, "4.1 ASCII");

  // Expected figures: 48 used points (the centre one is not), tags in input order.
  const int numPoints = N * N, centre = (N / 2) * N + N / 2;
  std::vector<long long> tagOf(numPoints, 0);
  long long next = 0;
  for (int p = 0; p < numPoints; ++p)
  {
    tagOf[p] = p == centre ? 0 : ++next;
  }
  const long long numNodes = next;
  const int outerEdges = 4 * (N - 1), holeEdges = 8, numCells = 33;

  Tokens names(f.Sections.at("PhysicalNames"));
  AQM_CHECK(names.Int() == 3, "three physical names");
  AQM_CHECK(names.Int() == 1 && names.Int() == 1 && names.Word() == "\"boundary_1\"", "1D tag 1");
  AQM_CHECK(names.Int() == 1 && names.Int() == 2 && names.Word() == "\"boundary_2\"", "1D tag 2");
  AQM_CHECK(names.Int() == 2 && names.Int() == 1 && names.Word() == "\"domain\"", "2D tag 1");
  AQM_CHECK(names.AtEnd(), "nothing else in $PhysicalNames");

  // Entities: 2 points, 2 curves (each in its physical group, closed on its point), 1 surface.
  Tokens entities(f.Sections.at("Entities"));
  AQM_CHECK(
    entities.Int() == 2 && entities.Int() == 2 && entities.Int() == 1 && entities.Int() == 0,
    "2 points, 2 curves, 1 surface, 0 volumes");
  std::map<int, std::array<double, 3>> pointEntity;
  for (int k = 1; k <= 2; ++k)
  {
    AQM_CHECK(entities.Int() == k, "point entity " << k);
    auto& x = pointEntity[k];
    x = { entities.Real(), entities.Real(), entities.Real() };
    AQM_CHECK(entities.Int() == 0, "point entity without physical group");
  }
  for (int k = 1; k <= 2; ++k)
  {
    AQM_CHECK(entities.Int() == k, "curve entity " << k);
    double box[6];
    for (double& b : box)
    {
      b = entities.Real();
    }
    const double lo = k == 1 ? 1000.0 : 1000.2, hi = k == 1 ? 1000.6 : 1000.4;
    AQM_CHECK(std::abs(box[0] - lo) < 1e-9 && std::abs(box[3] - hi) < 1e-9,
      "curve " << k << " bounding box in x: " << box[0] << " " << box[3]);
    AQM_CHECK(entities.Int() == 1 && entities.Int() == k, "curve " << k << " in physical " << k);
    AQM_CHECK(entities.Int() == 2 && entities.Int() == k && entities.Int() == -k,
      "curve " << k << " bounded by point " << k << " at both ends");
  }
  AQM_CHECK(entities.Int() == 1, "surface entity 1");
  for (int i = 0; i < 6; ++i)
  {
    entities.Real();
  }
  AQM_CHECK(entities.Int() == 1 && entities.Int() == 1, "surface in physical 1");
  AQM_CHECK(entities.Int() == 2 && entities.Int() == 1 && entities.Int() == 2,
    "surface bounded by curves 1 and 2");
  AQM_CHECK(entities.AtEnd(), "nothing else in $Entities");

  // Nodes: every tag once, on the entity it belongs to, with the exact coordinates.
  Tokens nodes(f.Sections.at("Nodes"));
  const long long numBlocks = nodes.Int();
  AQM_CHECK(numBlocks == 5, "5 node blocks (2 points, 2 curves, the surface): " << numBlocks);
  AQM_CHECK(nodes.Int() == numNodes && nodes.Int() == 1 && nodes.Int() == numNodes,
    numNodes << " nodes, tags 1.." << numNodes);
  std::map<long long, std::pair<int, int>> entityOfTag; // tag -> (dim, entity)
  std::map<long long, std::array<double, 3>> coordinates;
  std::map<std::pair<int, int>, int> nodesOnEntity;
  for (long long b = 0; b < numBlocks; ++b)
  {
    const int dim = static_cast<int>(nodes.Int()), entity = static_cast<int>(nodes.Int());
    AQM_CHECK(nodes.Int() == 0, "no parametric coordinates");
    const long long n = nodes.Int();
    std::vector<long long> tags;
    for (long long i = 0; i < n; ++i)
    {
      tags.push_back(nodes.Int());
      AQM_CHECK(!entityOfTag.count(tags.back()), "node tag " << tags.back() << " once");
      entityOfTag[tags.back()] = { dim, entity };
    }
    for (long long t : tags)
    {
      coordinates[t] = { nodes.Real(), nodes.Real(), nodes.Real() };
    }
    nodesOnEntity[{ dim, entity }] += static_cast<int>(n);
  }
  AQM_CHECK(nodes.AtEnd(), "nothing else in $Nodes");
  AQM_CHECK(static_cast<long long>(entityOfTag.size()) == numNodes, "every node tag present");
  int exact = 0;
  for (int p = 0; p < numPoints; ++p)
  {
    double x[3];
    grid->GetPoint(p, x);
    if (tagOf[p] && coordinates.count(tagOf[p]))
    {
      const auto& c = coordinates[tagOf[p]];
      exact += c[0] == x[0] && c[1] == x[1] && c[2] == x[2];
    }
  }
  AQM_CHECK(exact == numNodes, "coordinates read back exactly (" << exact << ")");
  const int onPoint1 = nodesOnEntity[{ 0, 1 }], onPoint2 = nodesOnEntity[{ 0, 2 }];
  const int onCurve1 = nodesOnEntity[{ 1, 1 }], onCurve2 = nodesOnEntity[{ 1, 2 }];
  const int onSurface = nodesOnEntity[{ 2, 1 }];
  AQM_CHECK(onPoint1 == 1 && onPoint2 == 1, "one node per point entity");
  AQM_CHECK(onCurve1 == outerEdges - 1 && onCurve2 == holeEdges - 1,
    "the other loop nodes on their curves: " << onCurve1 << ", " << onCurve2);
  AQM_CHECK(onSurface == numNodes - outerEdges - holeEdges, "interior nodes: " << onSurface);
  // The point entities sit at their node: point 1 at point index 0 (loop 1 starts at its smallest
  // index, the corner (1000, -5)).
  AQM_CHECK(pointEntity[1][0] == 1000.0 && pointEntity[1][1] == -5.0, "point entity 1 at node 1");

  // Elements: the lines on their curves (closed chains, the domain on the left), then the cells
  // with tag c + 1 and their nodes in the input's order.
  std::map<std::pair<long long, long long>, int> cellEdges; // directed edge (tags) -> cell
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    grid->GetCellPoints(c, n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      cellEdges[{ tagOf[ids[k]], tagOf[ids[(k + 1) % n]] }] = static_cast<int>(c);
    }
  }
  Tokens elements(f.Sections.at("Elements"));
  const long long elementBlocks = elements.Int();
  const long long numElements = numCells + outerEdges + holeEdges;
  AQM_CHECK(elementBlocks == 4, "4 element blocks (2 curves, quads, triangles)");
  AQM_CHECK(elements.Int() == numElements && elements.Int() == 1 && elements.Int() == numElements,
    numElements << " elements, tags 1.." << numElements);
  std::set<long long> elementTags;
  std::map<int, int> linesOnCurve;
  int quads = 0, triangles = 0, leftOfDomain = 0, onOwnCurve = 0, sameCell = 0, validNodes = 0;
  for (long long b = 0; b < elementBlocks; ++b)
  {
    const int dim = static_cast<int>(elements.Int()), entity = static_cast<int>(elements.Int());
    const int type = static_cast<int>(elements.Int());
    const long long n = elements.Int();
    const int size = type == 1 ? 2 : (type == 2 ? 3 : (type == 3 ? 4 : 0));
    AQM_CHECK(size > 0 && (dim == 1) == (type == 1) && (dim != 2 || entity == 1),
      "block (" << dim << ", " << entity << ", type " << type << ")");
    std::map<long long, long long> chain;
    for (long long e = 0; e < n && size > 0; ++e)
    {
      const long long tag = elements.Int();
      AQM_CHECK(elementTags.insert(tag).second, "element tag " << tag << " once");
      std::vector<long long> v(size);
      for (auto& x : v)
      {
        x = elements.Int();
        validNodes += x >= 1 && x <= numNodes;
      }
      if (type == 1)
      {
        ++linesOnCurve[entity];
        chain[v[0]] = v[1];
        leftOfDomain += cellEdges.count({ v[0], v[1] }) > 0;
        const auto on = [&](long long t)
        {
          const auto de = entityOfTag[t];
          return de.second == entity && (de.first == 0 || de.first == 1);
        };
        onOwnCurve += on(v[0]) && on(v[1]);
        AQM_CHECK(tag > numCells, "line tags after the cells");
        continue;
      }
      ++(type == 3 ? quads : triangles);
      vtkIdType nc;
      const vtkIdType* ids;
      grid->GetCellPoints(tag - 1, nc, ids);
      bool same = nc == size;
      for (int k = 0; same && k < size; ++k)
      {
        same = tagOf[ids[k]] == v[k];
      }
      sameCell += same;
    }
    if (type == 1)
    {
      // One closed chain: following it from any line returns after n lines.
      long long start = chain.begin()->first, p = start, steps = 0;
      do
      {
        p = chain.count(p) ? chain[p] : -1;
        ++steps;
      } while (p != start && p != -1 && steps <= n);
      AQM_CHECK(p == start && steps == n, "curve " << entity << ": one closed chain of lines");
    }
  }
  AQM_CHECK(elements.AtEnd(), "nothing else in $Elements");
  AQM_CHECK(linesOnCurve[1] == outerEdges && linesOnCurve[2] == holeEdges,
    "boundary_1 (outer) has " << linesOnCurve[1] << " lines, boundary_2 (hole) "
                              << linesOnCurve[2]);
  AQM_CHECK(leftOfDomain == outerEdges + holeEdges, "every line runs as its cell's edge");
  AQM_CHECK(onOwnCurve == outerEdges + holeEdges, "every line's nodes on its own curve or point");
  AQM_CHECK(quads == 31 && triangles == 2, "31 quads and 2 triangles on the surface");
  AQM_CHECK(
    sameCell == numCells, "cell c is element c + 1 with its nodes in order (" << sameCell << ")");
  const long long refs = 2 * (outerEdges + holeEdges) + 4 * 31 + 3 * 2;
  AQM_CHECK(validNodes == refs, "every element refers to existing nodes");

  // The same mesh as vtkPolyData of VTK_POLYGON cells writes the same file.
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(grid->GetPoints());
  vtkNew<vtkCellArray> polys;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    grid->GetCellPoints(c, n, ids);
    polys->InsertNextCell(n, ids);
  }
  poly->SetPolys(polys);
  const std::string polyPath = dir + "/gmsh_hole_poly.msh";
  WriteWithVTK(poly, polyPath, ok);
  std::ifstream a(path), b(polyPath);
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  AQM_CHECK(ok == 1 && sa.str() == sb.str(), "vtkPolyData input writes the same file");
}

/// Boundary curves: FindBoundaryCurves on the hole grid (its loops' corners the domain's), then
/// the writer's curve groups, their pieces and ends; a curve of one edge (an empty node block);
/// bad BoundaryCurve arrays.
void TestCurves(const std::string& dir)
{
  auto grid = HoleGrid();
  const double x0 = 1000.0, x1 = 1000.6, y0 = -5.0, y1 = -5.0 + 0.3 * (N - 1);
  const double hx0 = 1000.2, hx1 = 1000.4, hy0 = -5.0 + 0.6, hy1 = -5.0 + 1.2;
  // The domain: the outer square counter-clockwise, the hole clockwise, corners only.
  const aqm::Domain domain({ { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } },
    { { hx0, hy0 }, { hx0, hy1 }, { hx1, hy1 }, { hx1, hy0 } } });
  aqm::PlanarCellMesh planar = aqm::ToPlanarCellMesh(grid);
  std::vector<aqm::Vec2> points;
  for (const auto& x : planar.Points)
  {
    points.push_back({ x[0], x[1] });
  }
  const auto loops = aqm::FindBoundaryLoops(planar);
  const aqm::BoundaryCurves curves = aqm::FindBoundaryCurves(points, loops, domain, 30.0);
  AQM_CHECK(curves.Count == 8, "8 curves (4 sides, 4 sides of the hole): " << curves.Count);
  // Each boundary point's curve is that of the side its edge runs along (the domain on the left:
  // the outer sides counter-clockwise from (x0, y0), the hole's clockwise from (hx0, hy0)).
  auto near = [](double a, double b) { return std::abs(a - b) < 1e-9; };
  auto expected = [&](aqm::Vec2 p)
  {
    if (near(p.y, y0) && !near(p.x, x1))
      return 1;
    if (near(p.x, x1) && !near(p.y, y1))
      return 2;
    if (near(p.y, y1) && !near(p.x, x0))
      return 3;
    if (near(p.x, x0) && !near(p.y, y0))
      return 4;
    if (p.x < hx0 - 1e-9 || p.x > hx1 + 1e-9 || p.y < hy0 - 1e-9 || p.y > hy1 + 1e-9)
      return 0;
    if (near(p.x, hx0) && !near(p.y, hy1))
      return 5;
    if (near(p.y, hy1) && !near(p.x, hx1))
      return 6;
    if (near(p.x, hx1) && !near(p.y, hy0))
      return 7;
    if (near(p.y, hy0) && !near(p.x, hx0))
      return 8;
    return 0;
  };
  int right = 0, boundary = 0;
  for (size_t p = 0; p < points.size(); ++p)
  {
    const int want = expected(points[p]);
    right += curves.Curve[p] == want;
    boundary += want > 0;
  }
  AQM_CHECK(right == static_cast<int>(points.size()) && boundary == 4 * (N - 1) + 8,
    "every point's curve as its side's (" << right << " of " << points.size() << ")");

  // Written through the VTK writer from the array: the loops' groups and then a group per curve.
  vtkNew<vtkIntArray> array;
  array->SetName("BoundaryCurve");
  for (const int c : curves.Curve)
  {
    array->InsertNextValue(c);
  }
  grid->GetPointData()->AddArray(array);
  const std::string path = dir + "/gmsh_curves.msh";
  int ok = 0;
  std::string errors = WriteWithVTK(grid, path, ok);
  AQM_CHECK(ok == 1 && errors.empty(), "the writer succeeds with curves: " << errors);
  MshFile f = ReadSections(path);
  Tokens names(f.Sections["PhysicalNames"]);
  AQM_CHECK(names.Int() == 11, "11 physical names (2 loops, 8 curves, the domain)");
  for (int tag = 1; tag <= 10; ++tag)
  {
    const std::string name = tag <= 2 ? "\"boundary_" + std::to_string(tag) + "\""
                                      : "\"curve_" + std::to_string(tag - 2) + "\"";
    AQM_CHECK(names.Int() == 1 && names.Int() == tag && names.Word() == name, "1D tag " << tag);
  }
  // Entities: a point at each curve's first node, each curve from its point to the next one's
  // of its loop, in its loop's group and its own.
  Tokens entities(f.Sections["Entities"]);
  AQM_CHECK(
    entities.Int() == 8 && entities.Int() == 8 && entities.Int() == 1 && entities.Int() == 0,
    "8 points, 8 curves, 1 surface");
  std::map<int, aqm::Vec2> at;
  for (int k = 1; k <= 8; ++k)
  {
    AQM_CHECK(entities.Int() == k, "point entity " << k);
    at[k] = { entities.Real(), entities.Real() };
    entities.Real();
    AQM_CHECK(entities.Int() == 0, "point entity without physical group");
  }
  for (int k = 1; k <= 8; ++k)
  {
    AQM_CHECK(entities.Int() == k, "curve entity " << k);
    for (int i = 0; i < 6; ++i)
    {
      entities.Real();
    }
    const long long groups = entities.Int(), loop = entities.Int(), tag = entities.Int();
    AQM_CHECK(
      groups == 2 && loop == (k <= 4 ? 1 : 2), "curve entity " << k << " in its loop's group");
    const long long bounds = entities.Int(), from = entities.Int(), to = entities.Int();
    const int next = k == 4 ? 1 : (k == 8 ? 5 : k + 1);
    AQM_CHECK(bounds == 2 && from == k && to == -next,
      "curve entity " << k << " from point " << k << " to point " << next);
    // Its first point is a corner, and its group that of the curve leaving that corner.
    const aqm::Vec2 p = at[k];
    AQM_CHECK(tag - 2 == expected(p),
      "curve entity " << k << " starts at a corner of curve " << expected(p) << " (" << tag - 2
                      << ")");
  }
  Tokens elements(f.Sections["Elements"]);
  elements.Int();
  elements.Int();
  elements.Int();
  elements.Int();
  for (int k = 1; k <= 8; ++k)
  {
    const long long dim = elements.Int(), entity = elements.Int(), type = elements.Int(),
                    n = elements.Int();
    AQM_CHECK(dim == 1 && entity == k && type == 1 && n == (k <= 4 ? N - 1 : 2),
      "curve entity " << k << ": " << n << " lines");
    for (long long e = 0; e < 3 * n; ++e)
    {
      elements.Int();
    }
  }

  // A curve of one edge: its node block is empty, its element block one line.
  int first = -1;
  for (size_t p = 0; p < points.size(); ++p)
  {
    first = near(points[p].x, x0) && near(points[p].y, y0) ? static_cast<int>(p) : first;
  }
  array->SetValue(first, 9);
  const std::string oneEdge = dir + "/gmsh_curves_one_edge.msh";
  WriteWithVTK(grid, oneEdge, ok);
  f = ReadSections(oneEdge);
  Tokens nodes(f.Sections["Nodes"]);
  const long long blocks = nodes.Int();
  nodes.Int();
  nodes.Int();
  nodes.Int();
  int empty = 0;
  for (long long b = 0; b < blocks; ++b)
  {
    nodes.Int();
    nodes.Int();
    nodes.Int();
    const long long n = nodes.Int();
    empty += n == 0;
    for (long long i = 0; i < 4 * n; ++i)
    {
      nodes.Real();
    }
  }
  Tokens lines(f.Sections["Elements"]);
  const long long elementBlocks = lines.Int();
  for (int i = 0; i < 3; ++i)
  {
    lines.Int();
  }
  int oneLine = 0;
  for (long long b = 0; b < elementBlocks; ++b)
  {
    lines.Int();
    lines.Int();
    const long long type = lines.Int(), n = lines.Int();
    oneLine += type == 1 && n == 1;
    const int size = type == 1 ? 2 : (type == 2 ? 3 : 4);
    for (long long i = 0; i < (size + 1) * n; ++i)
    {
      lines.Int();
    }
  }
  AQM_CHECK(ok == 1 && blocks == 19 && empty == 1 && oneLine == 1 && lines.AtEnd(),
    "a one-edge curve: 9 points, 9 curves, the surface; one empty node block, one block of one "
    "line ("
      << blocks << ", " << empty << ", " << oneLine << ")");

  // A boundary point of curve 0 (as after a filter that changed the boundary): its edge is on
  // no curve, a piece in boundary_1's group only; the file is written.
  array->SetValue(first, 0);
  errors = WriteWithVTK(grid, oneEdge, ok);
  f = ReadSections(oneEdge);
  Tokens noCurve(f.Sections["Entities"]);
  const long long numPoints = noCurve.Int();
  for (int i = 0; i < 3; ++i)
  {
    noCurve.Int();
  }
  for (long long k = 0; k < 5 * numPoints; ++k)
  {
    noCurve.Real();
  }
  int loopOnly = 0;
  for (long long k = 0; k < numPoints; ++k)
  {
    for (int i = 0; i < 7; ++i)
    {
      noCurve.Real();
    }
    const long long groups = noCurve.Int();
    std::vector<long long> tags;
    for (long long g = 0; g < groups; ++g)
    {
      tags.push_back(noCurve.Int());
    }
    loopOnly += groups == 1 && tags[0] == 1;
    for (long long b = noCurve.Int(); b > 0; --b)
    {
      noCurve.Int();
    }
  }
  AQM_CHECK(ok == 1 && errors.empty() && numPoints == 9 && loopOnly == 1,
    "an edge on curve 0: 9 curve entities, one in boundary_1 only (" << numPoints << ", "
                                                                     << loopOnly << ") " << errors);

  // Bad arrays: an error naming BoundaryCurve, no file.
  std::remove(path.c_str());
  array->SetValue(first, -1);
  errors = WriteWithVTK(grid, path, ok);
  AQM_CHECK(ok == 0 && errors.find("BoundaryCurve") != std::string::npos && !Exists(path),
    "a boundary point of curve -1: " << errors);
  vtkNew<vtkDoubleArray> twoComponents;
  twoComponents->SetName("BoundaryCurve");
  twoComponents->SetNumberOfComponents(2);
  twoComponents->SetNumberOfTuples(grid->GetNumberOfPoints());
  twoComponents->Fill(1.0);
  grid->GetPointData()->AddArray(twoComponents);
  errors = WriteWithVTK(grid, path, ok);
  AQM_CHECK(ok == 0 && errors.find("components") != std::string::npos && !Exists(path),
    "a BoundaryCurve of two components: " << errors);
}

/// Core: loop order and starts; its errors.
void TestCore()
{
  // Two disjoint squares, the small one first in the point order: the large one is loop 1.
  aqm::PlanarCellMesh m;
  m.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 5, 0, 0 }, { 9, 0, 0 },
    { 9, 4, 0 }, { 5, 4, 0 } };
  m.Cells = { { 0, 1, 2, 3 }, { 6, 7, 4, 5 } };
  const auto loops = aqm::FindBoundaryLoops(m);
  AQM_CHECK(loops.size() == 2 && loops[0].Nodes.front() == 4 && loops[1].Nodes.front() == 0,
    "loops by decreasing area, each from its smallest index");
  AQM_CHECK(loops.size() == 2 && std::abs(loops[0].SignedArea - 16.0) < 1e-12 &&
      std::abs(loops[1].SignedArea - 1.0) < 1e-12,
    "signed areas 16 and 1");
  std::ostringstream out;
  const auto summary = aqm::WriteGmsh(m, out);
  AQM_CHECK(summary.Nodes == 8 && summary.Quads == 2 && summary.LoopEdges.size() == 2,
    "summary of two squares");

  auto fails = [](const char* what, const aqm::PlanarCellMesh& bad, const std::string& keyword)
  {
    std::ostringstream o;
    std::string message;
    try
    {
      aqm::WriteGmsh(bad, o);
    }
    catch (const aqm::InputError& e)
    {
      message = e.what();
    }
    AQM_CHECK(message.find(keyword) != std::string::npos,
      what << ": error naming '" << keyword << "' (got '" << message << "')");
    AQM_CHECK(o.str().empty(), what << ": nothing written");
  };
  aqm::PlanarCellMesh empty;
  fails("empty mesh", empty, "no cells");
  aqm::PlanarCellMesh cw = m;
  cw.Cells[0] = { 0, 3, 2, 1 };
  fails("clockwise cell", cw, "clockwise");
  aqm::PlanarCellMesh range = m;
  range.Cells[0][2] = 42;
  fails("bad point index", range, "does not exist");
  // Three triangles on one edge (0, 1).
  aqm::PlanarCellMesh fan;
  fan.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 1, 0 }, { 0.5, 2, 0 }, { 0.5, 3, 0 } };
  fan.Cells = { { 0, 1, 2, -1 }, { 0, 1, 3, -1 }, { 0, 1, 4, -1 } };
  fails("edge of three cells", fan, "shared by 3 cells");
  // Two squares touching at one corner: the boundary passes point 2 twice.
  aqm::PlanarCellMesh pinch;
  pinch.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 2, 1, 0 }, { 2, 2, 0 },
    { 1, 2, 0 } };
  pinch.Cells = { { 0, 1, 2, 3 }, { 2, 4, 5, 6 } };
  fails("boundary touching itself", pinch, "touches itself");
  // ChainBoundaryLoops given successors directly (the mesher's BoundaryLoop array): a chain that
  // runs into a loop already made, or that ends, is an error, never an endless walk.
  auto chainFails = [](const char* what, const std::vector<int>& next, const std::string& keyword)
  {
    std::string message;
    try
    {
      aqm::ChainBoundaryLoops(next, [](int i) { return std::array<double, 2>{ 1.0 * i, 0.0 }; });
    }
    catch (const aqm::InputError& e)
    {
      message = e.what();
    }
    AQM_CHECK(message.find(keyword) != std::string::npos,
      what << ": error naming '" << keyword << "' (got '" << message << "')");
  };
  chainFails("a chain into a loop", { 1, 2, 0, 1 }, "touches itself at point 1");
  chainFails("an open chain", { 1, 2, -1 }, "not closed at point 2");
  chainFails("no boundary", { -1, -1 }, "no boundary");
  // BoundaryCurve given to the core: one value per point, none negative.
  aqm::PlanarCellMesh curves = m;
  curves.BoundaryCurve.assign(m.Points.size() - 1, 1);
  fails("BoundaryCurve of the wrong size", curves, "7 values for 8 points");
  curves.BoundaryCurve.assign(m.Points.size(), 1);
  curves.BoundaryCurve[5] = -2;
  fails("a negative BoundaryCurve", curves, "is -2, not a curve number");
  // Second-order nodes given to the core: one set per cell, quads only, shared middles.
  aqm::PlanarCellMesh strip; // two unit squares side by side, the edge 1-4 shared
  strip.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 2, 0, 0 }, { 2, 1, 0 } };
  strip.Cells = { { 0, 1, 2, 3 }, { 1, 4, 5, 2 } };
  for (int i = 0; i < 8; ++i)
  {
    strip.Points.push_back({ 0.1 * i, 0.5, 0 }); // points 6.. (placement not checked)
  }
  strip.SecondOrder = { { 6, 7, 8, 9, -1 }, { 10, 11, 12, 7, -1 } };
  std::ostringstream good;
  aqm::WriteGmsh(strip, good);
  const std::string text = good.str();
  // Tags are indices + 1. The quads' rows: the corners, then the edges' middles; the boundary's
  // 3-node lines: the ends, then the middle, the middle of the shared edge 1-2 (node 8) on none.
  AQM_CHECK(
    text.find("\n2 1 16 2\n1 1 2 3 4 7 8 9 10\n2 2 5 6 3 11 12 13 8\n") != std::string::npos,
    "two 8-node quads in one block of type 16, nodes in VTK's order");
  int lines = 0, middlesRight = 0;
  const std::map<std::pair<int, int>, int> middleOf = { { { 1, 2 }, 7 }, { { 2, 5 }, 11 },
    { { 5, 6 }, 12 }, { { 6, 3 }, 13 }, { { 3, 4 }, 9 }, { { 4, 1 }, 10 } };
  const std::string tmp = "gmsh_strip.msh";
  std::ofstream(tmp) << text;
  const MshFile parsed = ReadSections(tmp);
  std::remove(tmp.c_str());
  Tokens elements(parsed.Sections.at("Elements"));
  const long long blocks = elements.Int();
  for (int i = 0; i < 3; ++i)
  {
    elements.Int();
  }
  for (long long b = 0; b < blocks; ++b)
  {
    elements.Int();
    elements.Int();
    const long long type = elements.Int(), n = elements.Int();
    const int size = type == 8 ? 3 : 8;
    for (long long e = 0; e < n; ++e)
    {
      elements.Int();
      std::vector<long long> v(size);
      for (auto& x : v)
      {
        x = elements.Int();
      }
      if (type == 8)
      {
        ++lines;
        const auto it = middleOf.find({ static_cast<int>(v[0]), static_cast<int>(v[1]) });
        middlesRight += it != middleOf.end() && it->second == v[2];
      }
    }
  }
  AQM_CHECK(lines == 6 && middlesRight == 6,
    "six 3-node boundary lines (type 8), each its two ends then its middle (" << middlesRight
                                                                              << ")");
  Tokens nodes(parsed.Sections.at("Nodes"));
  const long long nodeBlocks = nodes.Int(), numNodes = nodes.Int();
  nodes.Int();
  nodes.Int();
  std::set<long long> seen;
  long long listed = 0;
  for (long long b = 0; b < nodeBlocks; ++b)
  {
    nodes.Int();
    nodes.Int();
    nodes.Int();
    const long long n = nodes.Int();
    for (long long i = 0; i < n; ++i)
    {
      seen.insert(nodes.Int());
      ++listed;
    }
    for (long long i = 0; i < 3 * n; ++i)
    {
      nodes.Real();
    }
  }
  AQM_CHECK(numNodes == 13 && listed == 13 && seen.size() == 13,
    "every node once in $Nodes (" << numNodes << ", " << listed << ", " << seen.size() << ")");
  aqm::PlanarCellMesh bad = strip;
  bad.SecondOrder.pop_back();
  fails("second-order nodes for one cell of two", bad, "second-order nodes for 1 cells of 2");
  bad = strip;
  bad.SecondOrder[1][3] = 13;
  fails("two middles for one edge", bad, "different middle nodes");
  bad = strip;
  bad.SecondOrder[1][4] = 13;
  fails("a 9-node quad among 8-node ones", bad, "of one kind only");
  bad = strip;
  bad.SecondOrder[1][0] = 4;
  fails("a corner as a middle node", bad, "is also a corner");
  bad = strip;
  bad.SecondOrder[1][1] = 6;
  fails("one node the middle of two edges", bad, "the middle of another edge");
  // The same quad twice.
  aqm::PlanarCellMesh twice = m;
  twice.Cells.push_back(m.Cells[0]);
  fails("duplicate cell", twice, "runs the same way");
}

/// VTK writer: bad input is an error, writes nothing and leaves an older file as it was.
void TestBadInput(const std::string& dir)
{
  const std::string path = dir + "/gmsh_bad.msh";
  std::remove(path.c_str());
  auto expectFailure = [&](const char* what, vtkDataObject* data, const std::string& keyword)
  {
    int ok = 1;
    const std::string errors = WriteWithVTK(data, path, ok);
    AQM_CHECK(ok == 0, what << ": Write() returns 0");
    AQM_CHECK(errors.find(keyword) != std::string::npos,
      what << ": error naming '" << keyword << "' (got '" << errors << "')");
    AQM_CHECK(!Exists(path) && !Exists(path + ".part"), what << ": no file written");
  };

  vtkNew<vtkPoints> points;
  for (int i = 0; i < 8; ++i)
  {
    points->InsertNextPoint(i & 1, (i >> 1) & 1, i >> 2);
  }
  vtkNew<vtkPolyData> strip;
  strip->SetPoints(points);
  vtkNew<vtkCellArray> strips;
  const vtkIdType s[4] = { 0, 1, 2, 3 };
  strips->InsertNextCell(4, s);
  strip->SetStrips(strips);
  expectFailure("triangle strip", strip, "vtkTriangleStrip");

  vtkNew<vtkUnstructuredGrid> hex;
  hex->SetPoints(points);
  const vtkIdType h[8] = { 0, 1, 3, 2, 4, 5, 7, 6 };
  hex->InsertNextCell(VTK_HEXAHEDRON, 8, h);
  expectFailure("hexahedron", hex, "vtkHexahedron");

  vtkNew<vtkUnstructuredGrid> empty;
  empty->SetPoints(points);
  expectFailure("empty mesh", empty, "no cells");

  vtkNew<vtkUnstructuredGrid> mixed; // a linear quad and an 8-node one
  vtkNew<vtkPoints> mixedPoints;
  for (int i = 0; i < 12; ++i)
  {
    mixedPoints->InsertNextPoint(0.5 * (i % 6), i < 6 ? 0.0 : 1.0, 0.0);
  }
  mixed->SetPoints(mixedPoints);
  const vtkIdType q4[4] = { 0, 2, 8, 6 }, q8[8] = { 2, 4, 10, 8, 3, 5, 9, 7 };
  mixed->InsertNextCell(VTK_QUAD, 4, q4);
  mixed->InsertNextCell(VTK_QUADRATIC_QUAD, 8, q8);
  expectFailure("linear and second-order cells", mixed, "not both");

  vtkNew<vtkPolyData> pentagon;
  pentagon->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  const vtkIdType p5[5] = { 0, 1, 3, 2, 4 };
  polys->InsertNextCell(5, p5);
  pentagon->SetPolys(polys);
  expectFailure("polygon of 5 points", pentagon, "of 5 points");

  // A good file stays as it was when a later write to the same name fails.
  int ok = 0;
  WriteWithVTK(HoleGrid(), path, ok);
  std::ifstream before(path);
  std::stringstream original;
  original << before.rdbuf();
  WriteWithVTK(hex, path, ok);
  std::ifstream after(path);
  std::stringstream kept;
  kept << after.rdbuf();
  AQM_CHECK(ok == 0 && !original.str().empty() && kept.str() == original.str(),
    "a failed write leaves the older file intact");
  AQM_CHECK(!Exists(path + ".part"), "no temporary file after the failed write");

  vtkNew<vtkGmshMeshWriter> noName;
  aqmtest::ErrorCapture errors(noName);
  noName->SetInputData(HoleGrid());
  AQM_CHECK(noName->Write() == 0 && errors.Text.find("FileName") != std::string::npos,
    "no FileName: an error");
}
}

/// Regions (PlanarCellMesh::Region) on a grid of 6 x 4 unit squares: columns 0 to 2 region 1 but
/// for an island of two squares (label 9: a closed interface); columns 3 to 5 region 2 below y = 2
/// and region 3 above (a triple junction of 1, 2, 3 inside at (3, 2)). Parsed back: the groups,
/// every node in one entity block (a region's inner nodes on its surface), each interface line
/// between a cell of its lower region on its left and one of its higher on its right, each
/// surface's signed curves running exactly along its cells' outer edges in their direction, the
/// closed interface on one point entity; and a Region array of the wrong size is an error.
void TestRegions(const std::string& dir)
{
  aqm::PlanarCellMesh m;
  const int nx = 6, ny = 4;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      m.Points.push_back({ double(i), double(j), 0.0 });
    }
  }
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const int a = j * (nx + 1) + i;
      m.Cells.push_back({ a, a + 1, a + nx + 2, a + nx + 1 });
      m.Region.push_back(i < 3 ? ((i == 1 && (j == 1 || j == 2)) ? 9 : 1) : (j < 2 ? 2 : 3));
    }
  }
  const std::string path = dir + "/gmsh_regions.msh";
  {
    std::ofstream out(path);
    const auto summary = aqm::WriteGmsh(m, out);
    AQM_CHECK(summary.Regions == std::vector<int>({ 1, 2, 3, 9 }) &&
        summary.Interfaces.size() == 4 &&
        summary.InterfaceEdges == std::vector<int>({ 2, 2, 6, 3 }),
      "regions: summary " << summary.Regions.size() << " regions, " << summary.Interfaces.size()
                          << " interfaces");
  }
  MshFile f = ReadSections(path);
  // Physical names.
  std::map<std::pair<int, int>, std::string> names;
  {
    Tokens t(f.Sections["PhysicalNames"]);
    const long long n = t.Int();
    for (long long k = 0; k < n; ++k)
    {
      const int dim = static_cast<int>(t.Int()), tag = static_cast<int>(t.Int());
      names[{ dim, tag }] = t.Word();
    }
  }
  const std::map<std::pair<int, int>, std::string> wantNames = { { { 1, 1 }, "\"boundary_1\"" },
    { { 1, 2 }, "\"interface_1_2\"" }, { { 1, 3 }, "\"interface_1_3\"" },
    { { 1, 4 }, "\"interface_1_9\"" }, { { 1, 5 }, "\"interface_2_3\"" },
    { { 2, 1 }, "\"region_1\"" }, { { 2, 2 }, "\"region_2\"" }, { { 2, 3 }, "\"region_3\"" },
    { { 2, 4 }, "\"region_9\"" } };
  AQM_CHECK(names == wantNames, "regions: the physical names (" << names.size() << ")");
  // Entities: curves' groups and end points, surfaces' signed curves.
  Tokens e(f.Sections["Entities"]);
  const long long numPoints = e.Int(), numCurves = e.Int(), numSurfaces = e.Int();
  e.Int();
  for (long long k = 0; k < numPoints; ++k)
  {
    e.Int();
    e.Real();
    e.Real();
    e.Real();
    e.Int();
  }
  std::map<long long, long long> curveGroup;
  std::map<long long, std::pair<long long, long long>> curveEnds;
  for (long long k = 0; k < numCurves; ++k)
  {
    const long long tag = e.Int();
    for (int b = 0; b < 6; ++b)
    {
      e.Real();
    }
    const long long groups = e.Int();
    curveGroup[tag] = e.Int(); // the loop's, or the interface's
    for (long long g = 1; g < groups; ++g)
    {
      e.Int();
    }
    e.Int(); // 2 bounding points
    const long long from = e.Int(), to = -e.Int();
    curveEnds[tag] = { from, to };
  }
  std::map<long long, std::vector<long long>> surfaceCurves;
  for (long long k = 0; k < numSurfaces; ++k)
  {
    const long long tag = e.Int();
    for (int b = 0; b < 6; ++b)
    {
      e.Real();
    }
    AQM_CHECK(e.Int() == 1 && e.Int() == tag, "regions: surface " << tag << " in its group");
    const long long bounding = e.Int();
    for (long long c = 0; c < bounding; ++c)
    {
      surfaceCurves[tag].push_back(e.Int());
    }
  }
  AQM_CHECK(numSurfaces == 4 && e.AtEnd(), "regions: 4 surfaces, nothing else in $Entities");
  int closed = 0;
  for (const auto& [tag, group] : curveGroup)
  {
    closed += group == 4 && curveEnds[tag].first == curveEnds[tag].second;
  }
  AQM_CHECK(closed == 1, "regions: the island's interface one closed curve (" << closed << ")");
  // Nodes: each in one block; a node of one region's cells only, and on none of its outer
  // edges, on that region's surface.
  const int regionTag[10] = { 0, 1, 2, 3, 0, 0, 0, 0, 0, 4 };
  std::map<int, std::set<int>> regionsAt;
  std::map<std::pair<int, int>, int> cellOf; // directed edge -> cell
  for (size_t c = 0; c < m.Cells.size(); ++c)
  {
    for (int k = 0; k < 4; ++k)
    {
      regionsAt[m.Cells[c][k]].insert(m.Region[c]);
      cellOf[{ m.Cells[c][k], m.Cells[c][(k + 1) % 4] }] = static_cast<int>(c);
    }
  }
  Tokens nodes(f.Sections["Nodes"]);
  const long long blocks = nodes.Int(), numNodes = nodes.Int();
  nodes.Int();
  nodes.Int();
  std::map<long long, int> seen;
  int misplaced = 0;
  for (long long b = 0; b < blocks; ++b)
  {
    const long long dim = nodes.Int(), entity = nodes.Int();
    nodes.Int();
    const long long n = nodes.Int();
    std::vector<long long> tags;
    for (long long k = 0; k < n; ++k)
    {
      tags.push_back(nodes.Int());
      ++seen[tags.back()];
    }
    for (long long k = 0; k < 3 * n; ++k)
    {
      nodes.Real();
    }
    for (const long long t : tags)
    {
      const auto& at = regionsAt[static_cast<int>(t - 1)];
      misplaced += dim == 2 && (at.size() != 1 || regionTag[*at.begin()] != entity);
    }
  }
  int twice = 0;
  for (const auto& [t, count] : seen)
  {
    twice += count != 1;
  }
  AQM_CHECK(numNodes == 35 && seen.size() == 35 && twice == 0 && misplaced == 0,
    "regions: every node in one block (" << seen.size() << ", " << twice << " twice), " << misplaced
                                         << " on another region's surface");
  // Elements: the lines of each curve.
  Tokens el(f.Sections["Elements"]);
  const long long elementBlocks = el.Int();
  el.Int();
  el.Int();
  el.Int();
  std::map<long long, std::vector<std::pair<int, int>>> lines; // curve -> its lines
  int wrongSide = 0;
  for (long long b = 0; b < elementBlocks; ++b)
  {
    const long long dim = el.Int(), entity = el.Int(), type = el.Int(), n = el.Int();
    for (long long k = 0; k < n; ++k)
    {
      el.Int();
      const int size = type == 1 ? 2 : (type == 3 ? 4 : 3);
      std::vector<int> ids;
      for (int i = 0; i < size; ++i)
      {
        ids.push_back(static_cast<int>(el.Int()) - 1);
      }
      if (dim == 1)
      {
        lines[entity].push_back({ ids[0], ids[1] });
        const auto left = cellOf.find({ ids[0], ids[1] });
        const auto right = cellOf.find({ ids[1], ids[0] });
        // An interface's lower region on its left; the boundary's cells on theirs.
        wrongSide += left == cellOf.end() ||
          (right != cellOf.end() && m.Region[left->second] >= m.Region[right->second]);
      }
    }
  }
  AQM_CHECK(wrongSide == 0, "regions: " << wrongSide << " lines with the wrong cells beside them");
  // Each surface's curves, oriented by their signs, are its cells' outer edges in their direction.
  for (const auto& [surface, curves] : surfaceCurves)
  {
    std::set<std::pair<int, int>> fromCurves, outer;
    for (const long long c : curves)
    {
      for (const auto& [a, b] : lines[c > 0 ? c : -c])
      {
        fromCurves.insert(c > 0 ? std::make_pair(a, b) : std::make_pair(b, a));
      }
    }
    for (size_t c = 0; c < m.Cells.size(); ++c)
    {
      if (regionTag[m.Region[c]] != surface)
      {
        continue;
      }
      for (int k = 0; k < 4; ++k)
      {
        const int a = m.Cells[c][k], b = m.Cells[c][(k + 1) % 4];
        const auto twin = cellOf.find({ b, a });
        if (twin == cellOf.end() || regionTag[m.Region[twin->second]] != surface)
        {
          outer.insert({ a, b });
        }
      }
    }
    AQM_CHECK(fromCurves == outer && !outer.empty(),
      "regions: surface " << surface << "'s curves run along its " << outer.size()
                          << " outer edges (" << fromCurves.size() << ")");
  }
  // A Region array of the wrong size.
  aqm::PlanarCellMesh bad = m;
  bad.Region.pop_back();
  std::ostringstream o;
  std::string message;
  try
  {
    aqm::WriteGmsh(bad, o);
  }
  catch (const aqm::InputError& err)
  {
    message = err.what();
  }
  AQM_CHECK(message.find("the Region array has 23 values for 24 cells") != std::string::npos &&
      o.str().empty(),
    "regions: a Region array of the wrong size: " << message);
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestGmshWriter OUTPUT_DIR\n";
    return 2;
  }
  TestHoleGrid(argv[1]);
  TestCurves(argv[1]);
  TestCore();
  TestBadInput(argv[1]);
  TestRegions(argv[1]);
  return aqmtest::Finish("TestGmshWriter");
}
