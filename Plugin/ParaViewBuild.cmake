# ParaView plugin build, included by the top-level CMakeLists.txt when
# CURVATURECYCLES_PARAVIEW_PLUGIN is ON (and then the only thing that configure builds).
#
# ParaView 5.11 carries its own VTK (9.2, libraries *-pv5.11.so) and exports the same VTK::*
# targets as the system VTK 9.1, so this must be a configure of its own, pointed at
# ParaView's CMake package:
#   cmake -S . -B build-pv -DCURVATURECYCLES_PARAVIEW_PLUGIN=ON \
#     -DParaView_DIR=<prefix>/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11
# Plugin/setup-paraview.sh makes such a prefix on Debian 12 and prints the ParaView_DIR.

# Without COMPONENTS, find_package(ParaView) also asks for the Qt client and its Qt5
# development packages; the plugin only needs the server side.
find_package(ParaView 5.11 REQUIRED COMPONENTS
  RemotingCore RemotingClientServerStream RemotingServerManager)
message(STATUS "CurvatureCycles: building the ParaView plugin against ParaView "
  "${ParaView_VERSION} (VTK ${VTK_VERSION}) from ${ParaView_DIR}")

# The module library gets a suffix (libCurvatureCyclesFilters-pv5.11.so) so that it can be
# installed next to the system-VTK build of the same module without a clash. No Python
# wrapping here: ParaView reaches the filters through the client-server wrapping and the
# server-manager XML, and the Python package `curvaturecycles` belongs to the system-VTK build.
set(CURVATURECYCLES_PARAVIEW_LIBRARY_SUFFIX
  "pv${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}")

if (BUILD_TESTING)
  include(CTest)
endif ()

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS curvaturecycles_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

# The plugin lands in <build>/lib/paraview-5.11/plugins/CurvatureCycles/CurvatureCycles.so,
# the layout ParaView searches, so PV_PLUGIN_PATH=<build>/lib/paraview-5.11/plugins works.
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS ${curvaturecycles_plugins}
  TARGET CurvatureCycles_paraview_plugins
  ADD_INSTALL_RPATHS ON
  # The headers belong to the system-VTK install of the module; the plugin is a binary.
  INSTALL_HEADERS OFF)

if (BUILD_TESTING)
  add_subdirectory(Plugin/Testing)
endif ()
