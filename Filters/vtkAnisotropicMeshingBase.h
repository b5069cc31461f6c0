/**
 * @class   vtkAnisotropicMeshingBase
 * @brief   Properties and helpers shared by vtkRectanglePacking and vtkAnisotropicQuadMesher: the
 *          metric specification, the sizing and the packing parameters.
 *
 * Input: a dataset in a plane z = constant (a vtkPolyData; any other dataset, such as the
 * mesher's own output, is read as its vertices, lines, polygons and strips: aqm::AsPolyData),
 * either
 *  - (a) polygonal cells (triangles, quads, polygons) covering the domain: the domain is their
 * union and the metric is interpolated over them (a background mesh), or
 *  - (b) closed polylines only (line/polyline cells): their even-odd nesting gives the domain with
 * its holes; a metric given at their points (and at optional vertex cells inside) is spread over
 * the domain by Laplacian smoothing on a background grid.
 *
 * The desired anisotropy is given in one of three ways (MetricMode):
 *  - TENSOR: a point-data tensor array (9 components, or 6 in VTK's symmetric order XX YY ZZ XY YZ
 *    XZ); only the in-plane 2x2 block M is read.
 *  - DIRECTION_SIZE_ASPECT: the paper's specification: a direction array (the minor axis X2, along
 *    which cells are short), a base size along it and an aspect ratio >= 1 (arrays or constants);
 *    across the direction the size is base size times aspect ratio.
 *  - UNIFORM: constant size, aspect ratio and angle of the long side.
 *
 * Metric convention (as MMG, BAMG and Gmsh): M = sum_i e_i e_i^T / h_i^2, with h_i the desired edge
 * length of the *final* quads along the unit eigenvector e_i; a perfect final edge has metric
 * length sqrt(e^T M e) = 1. The final mesh splits every element once, so cells are packed at twice
 * that size, that is, with the packing metric M/4 (the paper's (2/d)^2).
 *
 * Errors (bad geometry, missing or malformed arrays, non-SPD tensors, a predicted node count above
 * MaximumNumberOfNodes) are reported with vtkErrorMacro and give empty outputs.
 */
#ifndef vtkAnisotropicMeshingBase_h
#define vtkAnisotropicMeshingBase_h

#include "aqmFiltersModule.h" // for export macro
#include "vtkAlgorithm.h"

#include <algorithm> // for std::min

class vtkDataObject;
class vtkPolyData;

namespace aqm
{
struct MetricOptions;
struct RectanglePackerSettings;
struct Problem;
struct RectanglePacking;
struct PackingStatistics;
}

class AQMFILTERS_EXPORT vtkAnisotropicMeshingBase : public vtkAlgorithm
{
public:
  vtkTypeMacro(vtkAnisotropicMeshingBase, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MetricModes
  {
    UNIFORM = 0,
    TENSOR = 1,
    DIRECTION_SIZE_ASPECT = 2
  };

  ///@{
  /**
   * How the metric is given. Default UNIFORM.
   */
  vtkSetClampMacro(MetricMode, int, UNIFORM, DIRECTION_SIZE_ASPECT);
  vtkGetMacro(MetricMode, int);
  ///@}

  ///@{
  /**
   * Names of the point-data arrays. TensorArray is used in TENSOR mode; DirectionArray, SizeArray
   * and AspectRatioArray in DIRECTION_SIZE_ASPECT mode. An empty SizeArray or AspectRatioArray name
   * means the constant UniformSize / UniformAspectRatio is used instead.
   */
  vtkSetStringMacro(TensorArray);
  vtkGetStringMacro(TensorArray);
  vtkSetStringMacro(DirectionArray);
  vtkGetStringMacro(DirectionArray);
  vtkSetStringMacro(SizeArray);
  vtkGetStringMacro(SizeArray);
  vtkSetStringMacro(AspectRatioArray);
  vtkGetStringMacro(AspectRatioArray);
  ///@}

  ///@{
  /**
   * Constant final edge length along the short side (base size). 0 (default) means automatic:
   * 1/30 of the domain's bounding-box diagonal.
   */
  vtkSetClampMacro(UniformSize, double, 0.0, 1e300);
  vtkGetMacro(UniformSize, double);
  ///@}

  ///@{
  /**
   * Constant aspect ratio (long side over short side), >= 1. Default 1.
   */
  vtkSetClampMacro(UniformAspectRatio, double, 1.0, 1e6);
  vtkGetMacro(UniformAspectRatio, double);
  ///@}

  ///@{
  /**
   * Constant angle of the long side with the x axis, in degrees. Default 0.
   */
  vtkSetClampMacro(UniformAngle, double, -360.0, 360.0);
  vtkGetMacro(UniformAngle, double);
  ///@}

  ///@{
  /**
   * Multiplies every requested size (scales the metric by 1/SizeScale^2). Default 1.
   */
  vtkSetClampMacro(SizeScale, double, 1e-6, 1e6);
  vtkGetMacro(SizeScale, double);
  ///@}

  ///@{
  /**
   * Boundary vertices whose turning angle exceeds this (degrees; by more than 1e-6, so that the
   * vertices of a regular 12-gon at 30 are all alike) are corners and become nodes. Default 30.
   * Those turning by more than MaximumBoundaryTurn are corners whatever this is: no boundary cell
   * may turn by more than that, so a node must lie there.
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Largest turning of the boundary over one boundary cell, in degrees: where the boundary curves
   * faster, it gets more (shorter) cells than the metric asks for, so that the chords stay close to
   * the curve. 180 turns the rule off. Default 50.
   */
  vtkSetClampMacro(MaximumBoundaryTurn, double, 5.0, 180.0);
  vtkGetMacro(MaximumBoundaryTurn, double);
  ///@}

  ///@{
  /**
   * Thin cells along curved walls: the cells are shortened along the boundary so that a chord of
   * two cells leaves the wall by at most this fraction of the cells' height there (their size
   * along the wall's normal); the limit grows back by a tenth of the distance from the wall.
   * Without it the quads at such a wall fold once the sagitta nears their height where the wall
   * bulges into the domain (a hole's circle, an airfoil), and shear where it bulges out (see
   * Filters/Core/aqmCurvatureLimit.h). The output's "Metric" array is the metric so limited. 0
   * turns the limit off. Default 0.5. Where quads fold at the boundary all the same (cells
   * oblique to a curved wall), vtkAnisotropicQuadMesher halves it, up to three times, with a
   * warning; the "CurvatureLimit" summary in the outputs' field data gives the ratio used.
   */
  vtkSetClampMacro(BoundarySagittaRatio, double, 0.0, 1e6);
  vtkGetMacro(BoundarySagittaRatio, double);
  ///@}

  ///@{
  /**
   * Where the metric is isotropic it has no axes; on, such regions get the axes of a smooth cross
   * field, fixed by the metric's axes where it has them and by the boundary's tangent elsewhere
   * (Filters/Core/aqmCrossField.h), so that the lattice there follows the walls and the layers
   * around it instead of the x axis or rounding noise. The output's "Metric" array carries those
   * axes (its sizes differ by a relative 1e-8 along them; vtkQuadMeshQuality still counts it
   * isotropic). Default on.
   */
  vtkSetMacro(OrientIsotropicRegions, bool);
  vtkGetMacro(OrientIsotropicRegions, bool);
  vtkBooleanMacro(OrientIsotropicRegions, bool);
  ///@}

  ///@{
  /**
   * For a domain given as closed loops, with the metric at their points and at vertex cells: on,
   * the metric is interpolated linearly (log-Euclidean) over the Delaunay triangulation of those
   * points constrained by the loops, each point's tensor exact; off (default), it is spread over a
   * 128 x 128 grid by Laplacian smoothing (the paper's section 4.3), which suits a few data points
   * but blurs dense ones, and cannot resolve a layer thinner than the grid (a wall-resolved metric
   * given at scattered points). Vertex cells at a loop's point or on the boundary are skipped.
   */
  vtkSetMacro(InterpolateScatteredMetric, bool);
  vtkGetMacro(InterpolateScatteredMetric, bool);
  vtkBooleanMacro(InterpolateScatteredMetric, bool);
  ///@}

  ///@{
  /**
   * Periodic boundaries: each translation (dx, dy), in the input's units, that is not (0, 0)
   * pairs every boundary curve (the boundary between two corners) with the curve that is it
   * translated by (dx, dy), their points matching one for one (to 1e-7 of the domain's extent):
   * the translated curve gets the nodes of the other, translated, and the mesh's point array
   * "PeriodicSource" gives each of its points the point it is the image of (-1 elsewhere;
   * vtkGmshMeshWriter writes the pairs as Gmsh's $Periodic section). Two translations make a
   * unit cell periodic both ways (its corners then all name the one that is no image). With a
   * RegionArray, the regions must meet an image and its source at the same places (their
   * interfaces' ends are corners): each region's piece of an image is the piece of a region,
   * maybe another, that runs there less the translation. A translation that pairs no curve is an
   * error, and so are regions that do not match across. Default (0, 0): none.
   */
  vtkSetVector2Macro(PeriodicTranslation1, double);
  vtkGetVector2Macro(PeriodicTranslation1, double);
  vtkSetVector2Macro(PeriodicTranslation2, double);
  vtkGetVector2Macro(PeriodicTranslation2, double);
  ///@}

  ///@{
  /**
   * Periodic boundaries by a rotation: (cx, cy, degrees), the centre in the input's units and the
   * angle counter-clockwise, pairs every boundary curve with the curve that is it rotated so (the
   * two straight sides of a sector of a rotor: the angle is the sector's), as the translations
   * do; PeriodicSource and the $Periodic section (its affine matrix the rotation) likewise. With
   * the translations, every motion pairs its own curves. Default (0, 0, 0): none.
   */
  vtkSetVector3Macro(PeriodicRotation, double);
  vtkGetVector3Macro(PeriodicRotation, double);
  ///@}

  ///@{
  /**
   * Seed of the (deterministic) packing. Default 1.
   */
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /**
   * Maximum number of dynamic-simulation steps. Default 200.
   */
  vtkSetClampMacro(MaximumNumberOfIterations, int, 0, 100000);
  vtkGetMacro(MaximumNumberOfIterations, int);
  ///@}

  ///@{
  /**
   * Packing stops with an error, before allocating, when the predicted node count exceeds this.
   * Default 5,000,000.
   */
  vtkSetClampMacro(MaximumNumberOfNodes, vtkIdType, 1, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfNodes, vtkIdType);
  ///@}

  ///@{
  /**
   * Initial configuration: 0 lattice (frontal insertion along the metric axes), 1 quadtree (the
   * paper's choice), 2 phase lattice (default: the lattice from a periodic global parametrization
   * where the metric has axes everywhere, is not uniform and the domain is not too fine for its
   * grid, else 0; the "PackingStatistics" field's "PhaseLattice" says which). See
   * Filters/Core/aqmInteriorPacking.h.
   */
  vtkSetClampMacro(InitialConfiguration, int, 0, 2);
  vtkGetMacro(InitialConfiguration, int);
  ///@}

  ///@{
  /**
   * Also output the rectangles (polygons). Default on; off gives only the node vertices.
   */
  vtkSetMacro(OutputRectangles, bool);
  vtkGetMacro(OutputRectangles, bool);
  vtkBooleanMacro(OutputRectangles, bool);
  ///@}

  /// The input domain (as vtkPolyDataAlgorithm::SetInputData).
  void SetInputData(vtkDataObject* input) { this->SetInputDataObject(0, input); }

  vtkTypeBool ProcessRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

protected:
  vtkAnisotropicMeshingBase();
  ~vtkAnisotropicMeshingBase() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  virtual int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) = 0;

  /// The turning angle above which a boundary vertex is a corner: the lower of FeatureAngle and
  /// MaximumBoundaryTurn. With FeatureAngle 180 (no corners) a right-angled corner of
  /// holes_reentrant was spanned by a boundary cell, which no cell may turn by, and three quads
  /// there were not convex (TestFuzzInputs).
  double CornerAngle() const { return std::min(this->FeatureAngle, this->MaximumBoundaryTurn); }
  /// Throws aqm::InputError naming the first property that is not a number (the clamping setters
  /// keep NaN; from Python or a state file it reaches the core otherwise).
  virtual void CheckProperties() const;
  /// The core's view of the properties.
  aqm::MetricOptions GetMetricOptions() const;
  aqm::RectanglePackerSettings GetPackerSettings();
  /// Field data "CurvatureLimit": how the metric was limited along curved walls, as JSON
  /// ({"LimitedVertices": boundary vertices limited, "SmallestRatio": the smallest limit over the
  /// cells' spacing the metric asked for along the wall, at those; 1 when none}), and
  /// "CrossField": how its isotropic regions were
  /// oriented ({"GridNodes": nodes of the field's grid inside the domain, "IsotropicNodes": those
  /// where the metric is isotropic, "Iterations": the relaxation's sweeps, 0 when the metric was
  /// left unchanged}), and "MetricTurn": how far the metric's long side turns over one cell's
  /// length, h1 |grad theta| in radians, sampled where its aspect ratio is 2 or more
  /// (aqmMetricTurn.h: {"Samples", "DomainSamples": a grid's cell centres there and inside the
  /// domain,
  /// "Median", "P90", "Max", "MaxAt": its statistics and where the largest is, "ShareAbove": the
  /// share of the samples above "PoorTurn" (0.2), "Warn": whether that is at least "WarnShare"}).
  static void AddMetricReports(vtkDataObject* output, const aqm::Problem& problem);
  /// A warning when the metric turns too fast for its cells over much of the domain (the
  /// "MetricTurn" report's Warn).
  void WarnOfMetricTurn(const aqm::Problem& problem);
  /// The packed cells as polydata: one rectangle and one vertex per node, with their arrays.
  void WritePacking(vtkPolyData* output, const aqm::Problem& problem,
    const aqm::RectanglePacking& packing, const aqm::PackingStatistics& stats) const;

  int MetricMode = UNIFORM;
  char* TensorArray = nullptr;
  char* DirectionArray = nullptr;
  char* SizeArray = nullptr;
  char* AspectRatioArray = nullptr;
  double UniformSize = 0.0;
  double UniformAspectRatio = 1.0;
  double UniformAngle = 0.0;
  double SizeScale = 1.0;
  double FeatureAngle = 30.0;
  double MaximumBoundaryTurn = 50.0;
  double BoundarySagittaRatio = 0.5;
  bool OrientIsotropicRegions = true;
  bool InterpolateScatteredMetric = false;
  double PeriodicTranslation1[2] = { 0.0, 0.0 };
  double PeriodicTranslation2[2] = { 0.0, 0.0 };
  double PeriodicRotation[3] = { 0.0, 0.0, 0.0 };
  int Seed = 1;
  int MaximumNumberOfIterations = 200;
  vtkIdType MaximumNumberOfNodes = 5000000;
  int InitialConfiguration = 2;
  bool OutputRectangles = true;

private:
  vtkAnisotropicMeshingBase(const vtkAnisotropicMeshingBase&) = delete;
  void operator=(const vtkAnisotropicMeshingBase&) = delete;
};

#endif
