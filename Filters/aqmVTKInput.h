// From a vtkPolyData and the metric options of the filters to the core's domain and metric field,
// and the few conversions back (field strings, tensors, a dataset's cells for the Gmsh writer).
//
// Coordinates are moved to the bounding box's centre and divided by its diagonal before meshing,
// and mapped back afterwards, so that domains offset by 1e9 or scaled by 1e-9 mesh like any other;
// the metric is transformed accordingly (M' = M * scale^2).
#ifndef aqmVTKInput_h
#define aqmVTKInput_h

#include "Core/aqmCrossField.h"
#include "Core/aqmCurvatureLimit.h"
#include "Core/aqmDomain.h"
#include "Core/aqmGmshWriter.h"
#include "Core/aqmHessianMetric.h"
#include "Core/aqmMetricField.h"
#include "Core/aqmMetricTurn.h"
#include "aqmFiltersModule.h"

#include "vtkIndent.h"
#include "vtkSmartPointer.h"

#include <array>
#include <functional>
#include <memory>
#include <ostream>
#include <string>

#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkDataSet;
class vtkPolyData;

namespace aqm
{
struct MetricOptions
{
  int Mode = 0; ///< 0 uniform, 1 tensor array, 2 direction + size + aspect
  std::string TensorArray, DirectionArray, SizeArray, AspectRatioArray;
  double UniformSize = 0.0; ///< 0: automatic, 1/30 of the bounding-box diagonal
  double UniformAspectRatio = 1.0;
  double UniformAngle = 0.0; ///< degrees, long side to the x axis
  double SizeScale = 1.0;
  /// The meshing filters' limit along curved walls (aqmCurvatureLimit.h; 0: none) and the corner
  /// angle it spares (degrees); ReadPointMetrics ignores both.
  double SagittaRatio = 0.5;
  double FeatureAngle = 30.0;
  /// The meshing filters give isotropic regions the axes of a smooth cross field (aqmCrossField.h)
  /// instead of the decomposition's arbitrary ones; ReadPointMetrics ignores it.
  bool OrientIsotropic = true;
  /// A metric at closed loops' points and vertex cells: interpolated linearly over the Delaunay
  /// triangulation of those points (constrained by the loops) instead of spread over a 128 x 128
  /// grid by Laplacian smoothing (the paper's section 4.3, the default).
  bool InterpolateScattered = false;
  /// Material interfaces (aqmRegions.h): a cell array of the polygonal cells whose whole numbers
  /// label the regions the mesh must follow (empty: none). ReadPointMetrics ignores it.
  std::string RegionArray;
  /// Periodic boundaries (aqmPeriodic.h): translations in the input's units, each pairing the
  /// boundary curves it maps onto one another (empty: none). ReadPointMetrics ignores them.
  std::vector<Vec2> PeriodicTranslations;
  /// Rotations pairing curves: (centre x, centre y, degrees counter-clockwise) in the input's
  /// units.
  std::vector<std::array<double, 3>> PeriodicRotations;
};

struct Problem
{
  Vec2 Origin;
  double Scale = 1.0;
  double Z = 0.0;
  std::unique_ptr<Domain> Dom; ///< in internal coordinates
  /// With MetricOptions::RegionArray: each region (by increasing label) as a domain of its own,
  /// its neighbours set (Domain::SetNeighbours), and its label.
  std::vector<Domain> Regions;
  std::vector<int> RegionLabels;
  /// In internal coordinates, limited along curved walls, its isotropic regions oriented.
  std::unique_ptr<MetricField> Field;
  CurvatureLimitReport CurvatureLimit;
  CrossFieldReport CrossField;
  MetricTurnReport MetricTurn; ///< of Field, in internal coordinates

  Vec2 ToWorld(Vec2 p) const { return Origin + Scale * p; }
  Vec2 ToInternal(Vec2 p) const { return (1.0 / Scale) * (p - Origin); }
};

/// Throws aqm::InputError naming what is wrong with the input.
AQMFILTERS_EXPORT Problem ReadProblem(vtkPolyData* input, const MetricOptions& options);

/// The meshing filters' input as polygonal data: a vtkPolyData as it is; any other dataset (an
/// unstructured grid, the mesher's own output, an image) with the same points and point data and
/// its cells as vertices, lines, polygons and strips (pixels and voxel-free images' cells as
/// quads). Throws aqm::InputError naming a cell of another kind (3D, higher order).
AQMFILTERS_EXPORT vtkSmartPointer<vtkPolyData> AsPolyData(vtkDataSet* input);

/// The metric (world units, final size, the size scale applied) at every point of any dataset, as
/// the filters read it. Throws aqm::InputError naming what is wrong (array, point).
AQMFILTERS_EXPORT std::vector<Metric> ReadPointMetrics(
  vtkDataSet* input, const MetricOptions& options);

/// The 9-component tensor written to VTK arrays: the 2x2 metric in the XY block, zero XZ and YZ,
/// and the larger in-plane eigenvalue as ZZ (isotropic in z at the short size).
AQMFILTERS_EXPORT void MetricToTensor9(const Metric& m, double t[9]);

/// A string property's value ("" for null).
inline std::string FromProperty(const char* s)
{
  return s ? std::string(s) : std::string();
}

/// The metric options from the metric properties the filters share (see
/// vtkAnisotropicMeshingBase), and their PrintSelf lines.
AQMFILTERS_EXPORT MetricOptions MakeMetricOptions(int mode, const char* tensorArray,
  const char* directionArray, const char* sizeArray, const char* aspectRatioArray,
  double uniformSize, double uniformAspectRatio, double uniformAngle, double sizeScale);
AQMFILTERS_EXPORT void PrintMetricOptions(
  std::ostream& os, vtkIndent indent, const MetricOptions& options);

/// True when an array-name property means "no array, use the constant".
AQMFILTERS_EXPORT bool IsNoArray(const std::string& name);

/// Adds to `output`'s field data a string array `name` holding the one value `value` (the filters'
/// JSON summaries and descriptions).
AQMFILTERS_EXPORT void AddFieldString(
  vtkDataObject* output, const char* name, const std::string& value);

/// Adds to `output`'s point data the metric as the 9-component tensor `name` (MetricToTensor9),
/// made the active tensors, and, unless `ellipseName` is empty, its ellipse tensor M^(-1/2) with a
/// thin z extent (1% of the short size), for Tensor Glyph.
AQMFILTERS_EXPORT void AddMetricArrays(vtkDataSet* output, const std::vector<Metric>& metrics,
  const std::string& name, const std::string& ellipseName);

/// A core progress callback for `algorithm` (a stage's name and the fraction done): sets its
/// progress text and progress, on the calling thread; false once AbortExecute is set.
AQMFILTERS_EXPORT std::function<bool(const char*, double)> StageProgress(vtkAlgorithm* algorithm);

/// The point arrays `arrayNames` of `input` on its 2D cells (triangles, quads and polygons as they
/// are, other 2D cells triangulated), for aqm::HessianMetric: each component of each array a
/// field, in order (U the first, Others the rest); the points relative to the bounding box's
/// centre. Throws aqm::InputError naming what is wrong (no name, a missing array or one named
/// twice, a point off the XY plane, no 2D cell).
AQMFILTERS_EXPORT SampledField ToSampledField(
  vtkDataSet* input, const std::vector<std::string>& arrayNames);

/// The points and the quad/triangle cells (VTK_TRIANGLE, VTK_QUAD, VTK_POLYGON of 3 or 4 points)
/// of `input`, or its second-order quads (VTK_QUADRATIC_QUAD, VTK_BIQUADRATIC_QUAD: the corners
/// in Cells, the other nodes in SecondOrder), as vtkGmshMeshWriter hands them to the core, with
/// its "BoundaryCurve" point array if it has one (one component of whole numbers >= 0) and its
/// "Region" cell array if it has one (one component of whole numbers); throws
/// aqm::InputError on other cells, on linear and second-order cells together, or on such an array
/// that is not.
AQMFILTERS_EXPORT PlanarCellMesh ToPlanarCellMesh(vtkDataSet* input);
}

#endif
