# The ParaView plugin CurvatureCycles: the module CurvatureCycles::Filters rebuilt against
# ParaView's VTK, plus one server-manager XML per filter (the proxies ParaView shows).
# Entered through paraview_plugin_build() in Plugin/ParaViewBuild.cmake.

# One XML per VTK class of the module (Filters/CMakeLists.txt lists the classes).
set(curvaturecycles_plugin_xmls
  CurvatureEdgeWeights.xml
  CurvatureFrame.xml
  CyclePairing.xml
  FundamentalCycles.xml
  OFFReader.xml
  )

paraview_add_plugin(CurvatureCycles
  VERSION "${PROJECT_VERSION}"
  MODULES CurvatureCycles::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  # Same source, other VTK: a suffixed library name, no tests of the module here (they run
  # in the system-VTK build), no Python wrapping.
  MODULE_ARGS
    LIBRARY_NAME_SUFFIX "${CURVATURECYCLES_PARAVIEW_LIBRARY_SUFFIX}"
    TEST_DIRECTORY_NAME "NONE"
  SERVER_MANAGER_XML ${curvaturecycles_plugin_xmls}
  # ON needs the Qt5 help tools (qhelpgenerator); the property documentation is in the XML
  # either way and shows in ParaView's tooltips and the Properties panel.
  XML_DOCUMENTATION OFF)
