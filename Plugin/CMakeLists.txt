# ParaView plugin AnisotropicQuadMesher: the filter proxies "Rectangle Packing" (RectanglePacking.xml),
# "Anisotropic Quad Mesher" and "Quad Mesh Quality" (AnisotropicQuadMesher.xml), "Metric Tensor"
# (MetricTensor.xml), "Metric From Hessian" (HessianMetric.xml), and the writer
# proxy "Gmsh MSH 4.1" (GmshWriter.xml, File > Save Data as *.msh), of the module AQM::Filters.
#
# This directory is added by paraview_plugin_build() in the top-level CMakeLists.txt, not by
# add_subdirectory(): paraview_add_plugin() refuses to run outside paraview_plugin_build().
# The module AQM::Filters is built by the top-level vtk_module_build(); MODULES only wraps it for
# ClientServer (it needs the module's wrap hierarchy, which vtk_module_build() writes because
# Debian's ParaView exports VTK::WrapHierarchy) and links it into the plugin.
#
# Output: <build>/lib/paraview-5.11/plugins/AnisotropicQuadMesher/AnisotropicQuadMesher.so

# A plugin built static (BUILD_SHARED_LIBS unset means static to paraview_add_plugin) cannot be
# loaded with LoadPlugin(): force a shared (MODULE) plugin whatever the rest of the project does.
set(BUILD_SHARED_LIBS ON)

# If the module itself was built static, it ends up inside the plugin's shared object: it must then
# be position independent.
get_target_property(_aqm_filters_target AQM::Filters ALIASED_TARGET)
if (NOT _aqm_filters_target)
  set(_aqm_filters_target AQM::Filters)
endif ()
get_target_property(_aqm_filters_type "${_aqm_filters_target}" TYPE)
if (_aqm_filters_type STREQUAL "STATIC_LIBRARY")
  set_property(TARGET "${_aqm_filters_target}" PROPERTY POSITION_INDEPENDENT_CODE ON)
endif ()

paraview_add_plugin(AnisotropicQuadMesher
  REQUIRED_ON_SERVER
  VERSION "0.1"
  MODULES AQM::Filters
  SERVER_MANAGER_XML RectanglePacking.xml AnisotropicQuadMesher.xml MetricTensor.xml HessianMetric.xml
    GmshWriter.xml
  # ON needs Qt5Help and a working xmlpatterns, which Debian's paraview-dev does not bring.
  XML_DOCUMENTATION OFF)
