/**
 * @class   vtkGmshMeshWriter
 * @brief   Writes a planar quad/triangle mesh as a Gmsh MSH 4.1 ASCII file, with a physical
 *          group per boundary loop and per boundary curve (for deal.II, FEniCS/dolfinx, MFEM and
 *          Gmsh itself).
 *
 * Input: any vtkDataSet (vtkUnstructuredGrid, vtkPolyData, ...) whose cells are VTK_QUAD,
 * VTK_TRIANGLE or VTK_POLYGON of 3 or 4 points, counter-clockwise in the xy plane (as
 * vtkAnisotropicQuadMesher makes them), or second-order quads of one kind, VTK_QUADRATIC_QUAD or
 * VTK_BIQUADRATIC_QUAD (Gmsh's 8-node and 9-node quads, types 16 and 10, with 3-node boundary
 * lines, type 8). Points and cells only are written, and the boundary's
 * curves when the input has a "BoundaryCurve" point array (vtkAnisotropicQuadMesher's): no other
 * point or cell data.
 *
 * The file: the 2D physical group 1 "domain" holds every cell; boundary loop k (loop 1 the largest
 * by area, i.e. the outer boundary of a connected mesh, then the holes) is the 1D physical group k
 * "boundary_k", one line element per boundary edge, the domain on its left; with a
 * "BoundaryCurve" array, the edges of curve c (those leaving the points where the array is c, a
 * whole number > 0) are also the 1D physical group "curve_c", tags following the loops'; edges
 * leaving points where it is 0 (a boundary changed by a filter after the mesher) are on no
 * curve, in their loop's group only. With a "Region" cell array (vtkAnisotropicQuadMesher's
 * RegionArray: whole numbers), each region L is a surface entity and the 2D physical group
 * "region_L" instead of "domain", and the edges between two regions' cells are the 1D groups
 * "interface_A_B" (A < B). With a "PeriodicSource" point array (vtkAnisotropicQuadMesher's
 * periodic boundaries: per point the index of the point it is the image of, -1 elsewhere), a
 * $Periodic section ties each image corner and each image curve piece to its master, with the
 * translation and the node pairs. Node tag i + 1 is
 * point i (when every point is used by a cell), element tag c + 1 is cell c. The full layout:
 * Filters/Core/aqmGmshWriter.h.
 *
 * Errors (other cell types, empty input, clockwise or degenerate cells, non-manifold edges or a
 * boundary that touches itself, a BoundaryCurve, Region or PeriodicSource array not as above;
 * second-order cells
 * mixed with linear ones, 8- with 9-node quads, or triangles with them, two middle nodes for one
 * edge, or a middle node that is also a corner, a centre or another edge's; a file that cannot be
 * written) go through vtkErrorMacro, set the error code and leave no file: the mesh goes to
 * FileName +
 * ".part" first, which is renamed to FileName only once complete. Write() returns 0 on any error.
 */
#ifndef vtkGmshMeshWriter_h
#define vtkGmshMeshWriter_h

#include "aqmFiltersModule.h" // for export macro
#include "vtkWriter.h"

class AQMFILTERS_EXPORT vtkGmshMeshWriter : public vtkWriter
{
public:
  static vtkGmshMeshWriter* New();
  vtkTypeMacro(vtkGmshMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to write (conventionally *.msh). Default none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * Writes the file; 1 on success, 0 on any error (no file written then).
   */
  int Write() override;

protected:
  vtkGmshMeshWriter();
  ~vtkGmshMeshWriter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;

private:
  vtkGmshMeshWriter(const vtkGmshMeshWriter&) = delete;
  void operator=(const vtkGmshMeshWriter&) = delete;
};

#endif
