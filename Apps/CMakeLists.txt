add_executable(aqmesh aqmesh.cxx)
target_link_libraries(aqmesh PRIVATE AQM::Filters VTK::IOXML VTK::IOLegacy VTK::FiltersGeometry VTK::CommonCore)
target_include_directories(aqmesh PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
install(TARGETS aqmesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
