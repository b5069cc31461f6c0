/**
 * @class   vtkHessianMetric
 * @brief   The metric from a solution's Hessian, for the mesh of an adaptation loop: solve on a
 *          coarse mesh, build the metric here, mesh the domain again with vtkAnisotropicQuadMesher.
 *
 * Input: any vtkDataSet with 2D cells in the XY plane (the mesh the solution is on) and one or more
 * point arrays of the solution (SolutionArray, and AddSolutionArray for more): each component of
 * each array is a field (a velocity's components, a pressure), and the metric refines for all of
 * them (their Hessians, each relative to its field's range, intersected). Output: the input with
 * the 9-component point arrays "Metric" (OutputArrayName, the project's convention, the active
 * tensors: ready for the meshers in TENSOR mode), "MetricEllipse" (EllipseArrayName, for Tensor
 * Glyph, as vtkAnisotropicMetricTensor) and "Hessian" (HessianArrayName: the first field's
 * recovered Hessian in the XY block), and a JSON summary
 * ("HessianMetric") in field data.
 *
 * The Hessian at each point is the least-squares quadratic fit to its neighbours' values (exact
 * for quadratic fields, boundary points included). The metric is the one optimal for the linear
 * interpolation error in the L^p norm (ErrorNorm; Loseille and Alauzet):
 * M = D (det |H|)^(-1/(2p+2)) |H|, p = infinity (ErrorNorm 0) giving M = D |H|, with the aspect
 * ratio at most MaximumAspectRatio, the sizes within [MinimumSize, MaximumSize], and D such that
 * the integral of sqrt(det M), the mesher's element count, is TargetElements, after a size
 * gradation (Gradation). See
 * Core/aqmHessianMetric.h.
 *
 * Progress: the stages (the fits, the fields' intersection, the scaling, each gradation) with
 * their share of the work; AbortExecute stops between them, with an empty output and no error.
 *
 * Errors (a missing or non-numeric array, a value that is not finite, no 2D cell, points off
 * the XY plane, bounds that exclude each other) are reported with vtkErrorMacro and give an empty
 * output. Warnings: linear fields (their Hessians vanish; all linear or constant: the metric is
 * uniform), and bounds that
 * keep the element count from the target.
 */
#ifndef vtkHessianMetric_h
#define vtkHessianMetric_h

#include "aqmFiltersModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"

#include <string> // for SolutionArrays
#include <vector> // for SolutionArrays

class AQMFILTERS_EXPORT vtkHessianMetric : public vtkDataSetAlgorithm
{
public:
  static vtkHessianMetric* New();
  vtkTypeMacro(vtkHessianMetric, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The point array of the solution; with AddSolutionArray, one of several (none named: the
   * input's active point scalars). Every component of an array is a field.
   */
  vtkSetStringMacro(SolutionArray);
  vtkGetStringMacro(SolutionArray);
  ///@}

  ///@{
  /**
   * More point arrays of the solution, after SolutionArray (if set): the metric refines for
   * every component of every array (ParaView's *Solution Arrays* list). A name given twice is
   * taken once. Components constant to rounding (a 2D velocity's z) are left out silently.
   */
  void AddSolutionArray(const char* name);
  void ClearSolutionArrays();
  int GetNumberOfSolutionArrays() const;
  const char* GetSolutionArrayName(int i) const;
  ///@}

  ///@{
  /**
   * The number of elements asked: the metric's complexity, the integral of sqrt(det M), which is
   * about the number of quads vtkAnisotropicQuadMesher makes. Default 2000.
   */
  vtkSetClampMacro(TargetElements, double, 1.0, 1e9);
  vtkGetMacro(TargetElements, double);
  ///@}

  ///@{
  /**
   * The p of the L^p norm of the interpolation error the metric is optimal for, >= 1; 0 means
   * infinity. Smaller p refines weak features too, larger p the strongest only. Default 2.
   */
  vtkSetClampMacro(ErrorNorm, double, 0.0, 1e6);
  vtkGetMacro(ErrorNorm, double);
  ///@}

  ///@{
  /**
   * Bounds of the final sizes; 0 means automatic: 1e-5 and 0.25 times the bounding-box diagonal.
   * Defaults 0.
   */
  vtkSetClampMacro(MinimumSize, double, 0.0, 1e300);
  vtkGetMacro(MinimumSize, double);
  vtkSetClampMacro(MaximumSize, double, 0.0, 1e300);
  vtkGetMacro(MaximumSize, double);
  ///@}

  ///@{
  /**
   * The largest aspect ratio of the metric. Default 100.
   */
  vtkSetClampMacro(MaximumAspectRatio, double, 1.0, 1e6);
  vtkGetMacro(MaximumAspectRatio, double);
  ///@}

  ///@{
  /**
   * Size gradation: along an edge of the input's cells, sizes grow by at most about this factor
   * per element of the metric, in every direction (Alauzet's gradation; 1 means none).
   * Default 1.3 (measured on the bundled front: see the README).
   */
  vtkSetClampMacro(Gradation, double, 1.0, 1e6);
  vtkGetMacro(Gradation, double);
  ///@}

  ///@{
  /**
   * Names of the output arrays. Defaults "Metric", "MetricEllipse" and "Hessian"; an empty
   * ellipse or Hessian name skips that array.
   */
  vtkSetStringMacro(OutputArrayName);
  vtkGetStringMacro(OutputArrayName);
  vtkSetStringMacro(EllipseArrayName);
  vtkGetStringMacro(EllipseArrayName);
  vtkSetStringMacro(HessianArrayName);
  vtkGetStringMacro(HessianArrayName);
  ///@}

protected:
  vtkHessianMetric();
  ~vtkHessianMetric() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* SolutionArray = nullptr;
  std::vector<std::string> SolutionArrays;
  double TargetElements = 2000.0;
  double ErrorNorm = 2.0;
  double MinimumSize = 0.0;
  double MaximumSize = 0.0;
  double MaximumAspectRatio = 100.0;
  double Gradation = 1.3;
  char* OutputArrayName = nullptr;
  char* EllipseArrayName = nullptr;
  char* HessianArrayName = nullptr;

private:
  vtkHessianMetric(const vtkHessianMetric&) = delete;
  void operator=(const vtkHessianMetric&) = delete;
};

#endif
