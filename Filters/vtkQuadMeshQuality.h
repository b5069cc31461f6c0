/**
 * @class   vtkQuadMeshQuality
 * @brief   Quality of any 2D mesh (quads and triangles) against a metric tensor point array,
 *          measured the same way whoever made the mesh.
 *
 * Input: a vtkDataSet in the XY plane whose cells are quads and triangles (second-order quads,
 * VTK_QUADRATIC_QUAD and VTK_BIQUADRATIC_QUAD, are measured by their corners' quads), with a point
 * tensor array (TensorArray, 9 or 6 components, the project's convention: final edge lengths, see
 * vtkAnisotropicMeshingBase). Output: the input with cell arrays "MetricScaledJacobian",
 * "PhysicalScaledJacobian", "EdgeLengthRatio" (worst max(l, 1/l) of the metric edge lengths l) and
 * "Alignment" (worst angle of an edge to the nearer principal axis, degrees; edges where the metric
 * is isotropic have no axes and are left out, a cell with only such edges gets NaN), and field
 * data "MeshQuality" (JSON summary: share of edges in [1/sqrt(2), sqrt(2)], scaled Jacobians,
 * alignment median and 90th percentile over the edges with axes, the share of the others
 * "IsotropicEdges", the shares of edges more than 10 degrees off, all and on the boundary
 * ("EdgesOff10Degrees", "BoundaryEdgesOff10Degrees"), elements over metric area, irregular
 * vertices) and "MeshValidity".
 * Definitions: Filters/Core/aqmMeshQuality.h. Cells oriented clockwise throughout are measured as
 * if counter-clockwise; mixed orientations count as invalid.
 */
#ifndef vtkQuadMeshQuality_h
#define vtkQuadMeshQuality_h

#include "aqmFiltersModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"

class vtkDataSet;

namespace aqm
{
struct MeshQuality;
/// Adds the per-cell arrays and the "MeshQuality" summary of `quality` to `output`; the per-cell
/// vectors of `quality` are moved out (released as they are copied).
AQMFILTERS_EXPORT void AddQualityArrays(vtkDataSet* output, MeshQuality&& quality);
}

class AQMFILTERS_EXPORT vtkQuadMeshQuality : public vtkDataSetAlgorithm
{
public:
  static vtkQuadMeshQuality* New();
  vtkTypeMacro(vtkQuadMeshQuality, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The point tensor array. Default "Metric".
   */
  vtkSetStringMacro(TensorArray);
  vtkGetStringMacro(TensorArray);
  ///@}

protected:
  vtkQuadMeshQuality();
  ~vtkQuadMeshQuality() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* TensorArray = nullptr;

private:
  vtkQuadMeshQuality(const vtkQuadMeshQuality&) = delete;
  void operator=(const vtkQuadMeshQuality&) = delete;
};

#endif
