# Benchmarks: programs that print figures (not tests).
# Run: build/bin/BenchmarkPacking Data; build/bin/BenchmarkMesher Data; build/bin/BenchmarkGraded Data;
# build/bin/BenchmarkHessian
add_executable(BenchmarkPacking BenchmarkPacking.cxx)
target_link_libraries(BenchmarkPacking PRIVATE AQM::Filters VTK::IOXML VTK::CommonCore)
target_include_directories(BenchmarkPacking PRIVATE "${PROJECT_SOURCE_DIR}/Filters" "${PROJECT_SOURCE_DIR}/Data" "${CMAKE_CURRENT_SOURCE_DIR}")
add_executable(BenchmarkMesher BenchmarkMesher.cxx)
target_link_libraries(BenchmarkMesher PRIVATE AQM::Filters VTK::IOXML VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
target_include_directories(BenchmarkMesher PRIVATE "${PROJECT_SOURCE_DIR}/Filters" "${PROJECT_SOURCE_DIR}/Data" "${CMAKE_CURRENT_SOURCE_DIR}")
add_executable(BenchmarkGraded BenchmarkGraded.cxx)
target_link_libraries(BenchmarkGraded PRIVATE AQM::Filters VTK::IOXML VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
target_include_directories(BenchmarkGraded PRIVATE "${PROJECT_SOURCE_DIR}/Filters" "${CMAKE_CURRENT_SOURCE_DIR}")
add_executable(BenchmarkHessian BenchmarkHessian.cxx)
target_link_libraries(BenchmarkHessian PRIVATE AQM::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_include_directories(BenchmarkHessian PRIVATE "${PROJECT_SOURCE_DIR}/Filters" "${PROJECT_SOURCE_DIR}/Data" "${CMAKE_CURRENT_SOURCE_DIR}")
