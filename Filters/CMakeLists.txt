# The algorithm lives in plain C++ under Core/ (namespace aqm); the vtk* classes wrap it thinly.
set(classes
  vtkAnisotropicMeshingBase
  vtkAnisotropicMetricTensor
  vtkAnisotropicQuadMesher
  vtkGmshMeshWriter
  vtkHessianMetric
  vtkQuadMeshQuality
  vtkRectanglePacking)
set(private_sources
  Core/aqmMetric.cxx
  Core/aqmMetricField.cxx
  Core/aqmCrossField.cxx
  Core/aqmMetricTurn.cxx
  Core/aqmCurvatureLimit.cxx
  Core/aqmDomain.cxx
  Core/aqmBoundaryPacking.cxx
  Core/aqmInteriorPacking.cxx
  Core/aqmPhaseLattice.cxx
  Core/aqmRectanglePacker.cxx
  Core/aqmPackingStats.cxx
  Core/aqmPredicates.cxx
  Core/aqmTriangulation.cxx
  Core/aqmQuadConversion.cxx
  Core/aqmDefectRepair.cxx
  Core/aqmMeshCheck.cxx
  Core/aqmQuadMesher.cxx
  Core/aqmAlignmentSolve.cxx
  Core/aqmQuadSmoothing.cxx
  Core/aqmMeshQuality.cxx
  Core/aqmGmshWriter.cxx
  Core/aqmBoundaryCurves.cxx
  Core/aqmQuadraticCells.cxx
  Core/aqmRegions.cxx
  Core/aqmPeriodic.cxx
  Core/aqmHessianMetric.cxx
  aqmVTKInput.cxx)
set(headers
  Core/aqmMetric.h
  Core/aqmMetricField.h
  Core/aqmCrossField.h
  Core/aqmMetricTurn.h
  Core/aqmCurvatureLimit.h
  Core/aqmDomain.h
  Core/aqmBoxTree.h
  Core/aqmPointGrid.h
  Core/aqmBoundaryPacking.h
  Core/aqmInteriorPacking.h
  Core/aqmPhaseLattice.h
  Core/aqmRectanglePacker.h
  Core/aqmPackingStats.h
  Core/aqmStatistics.h
  Core/aqmPredicates.h
  Core/aqmTriangulation.h
  Core/aqmQuadConversion.h
  Core/aqmDefectRepair.h
  Core/aqmMeshCheck.h
  Core/aqmQuadMesher.h
  Core/aqmAlignmentSolve.h
  Core/aqmQuadSmoothing.h
  Core/aqmMeshQuality.h
  Core/aqmGmshWriter.h
  Core/aqmBoundaryCurves.h
  Core/aqmQuadraticCells.h
  Core/aqmRegions.h
  Core/aqmPeriodic.h
  Core/aqmHessianMetric.h
  Core/aqmError.h
  Core/aqmEdgeKey.h
  aqmVTKInput.h)
vtk_module_add_module(AQM::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${headers})
vtk_module_include(AQM::Filters PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>")
vtk_module_link(AQM::Filters PRIVATE Eigen3::Eigen)
# The exact predicates' error-free transformations (TwoSum, TwoProduct) need every operation
# rounded as written: no contraction into fused multiply-adds (GCC's default in its GNU modes,
# effective wherever the target has FMA instructions). aqmPredicates.cxx refuses -ffast-math.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(Core/aqmPredicates.cxx PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
