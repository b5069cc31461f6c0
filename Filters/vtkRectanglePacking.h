/**
 * @class   vtkRectanglePacking
 * @brief   Close packing of anisotropic rectangular cells over a planar domain (steps 1 to 4 of
 *          Shimada, Yamada and Itoh's anisotropic quad meshing method), so that a user can look at
 *          the node distribution a metric gives (the paper's Figures 10b, 11b).
 *
 * Input and metric: see vtkAnisotropicMeshingBase.
 *
 * Output: one rectangle polygon per node (oriented and sized as packed) and the node itself as a
 * vertex cell. Point data: "Size" (packed short side), "AspectRatio", "Kind" (0 corner, 1 boundary,
 * 2 interior). Cell data: "Kind" and "CellType" (0 rectangle, 1 node). Field data:
 * "PackingStatistics" (JSON) and "PredictedNodeCount".
 *
 * @sa vtkAnisotropicQuadMesher
 */
#ifndef vtkRectanglePacking_h
#define vtkRectanglePacking_h

#include "aqmFiltersModule.h" // for export macro
#include "vtkAnisotropicMeshingBase.h"

class AQMFILTERS_EXPORT vtkRectanglePacking : public vtkAnisotropicMeshingBase
{
public:
  static vtkRectanglePacking* New();
  vtkTypeMacro(vtkRectanglePacking, vtkAnisotropicMeshingBase);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The output (port 0).
  vtkPolyData* GetOutput();

protected:
  vtkRectanglePacking();
  ~vtkRectanglePacking() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkRectanglePacking(const vtkRectanglePacking&) = delete;
  void operator=(const vtkRectanglePacking&) = delete;
};

#endif
