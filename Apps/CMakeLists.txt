# Rendering helpers shared by `aqmesh --png` and the baseline-image tests.
add_library(aqmRender STATIC aqmRender.cxx)
target_link_libraries(aqmRender PUBLIC VTK::CommonCore VTK::CommonDataModel
  PRIVATE AQM::Filters VTK::FiltersCore VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle
          VTK::IOImage VTK::ImagingCore)
target_include_directories(aqmRender PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(aqmRender PROPERTIES POSITION_INDEPENDENT_CODE ON)
vtk_module_autoinit(TARGETS aqmRender MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingFreeType)

# Installed, bin/aqmesh finds lib/libaqmFilters.so through an RPATH relative to itself.
file(RELATIVE_PATH _aqm_bin_to_lib "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_INSTALL_RPATH "$ORIGIN/${_aqm_bin_to_lib}")

add_executable(aqmesh aqmesh.cxx)
target_link_libraries(aqmesh PRIVATE AQM::Filters aqmRender VTK::IOXML VTK::IOLegacy VTK::FiltersGeometry
  VTK::CommonCore VTK::RenderingCore VTK::RenderingOpenGL2)
target_include_directories(aqmesh PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
target_compile_definitions(aqmesh PRIVATE AQM_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS aqmesh MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
install(TARGETS aqmesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
