# The CMake package: find_package(CurvatureCycles) in an outside project gives the
# imported targets CurvatureCycles::Filters and CurvatureCycles::Core (and pulls in the VTK
# and the Eigen they were built against). The config files go where vtk_module_build writes
# the build tree's targets and module properties (curvaturecycles_cmake_destination, the
# top-level CMakeLists.txt), so that <build>/lib/cmake/CurvatureCycles is a package too.
include(CMakePackageConfigHelpers)
set(curvaturecycles_cmake_build_dir "${CMAKE_BINARY_DIR}/${curvaturecycles_cmake_destination}")
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/CurvatureCyclesConfig.cmake.in"
  "${curvaturecycles_cmake_build_dir}/CurvatureCyclesConfig.cmake"
  INSTALL_DESTINATION "${curvaturecycles_cmake_destination}")
write_basic_package_version_file(
  "${curvaturecycles_cmake_build_dir}/CurvatureCyclesConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMajorVersion)
install(FILES
  "${curvaturecycles_cmake_build_dir}/CurvatureCyclesConfig.cmake"
  "${curvaturecycles_cmake_build_dir}/CurvatureCyclesConfigVersion.cmake"
  DESTINATION "${curvaturecycles_cmake_destination}")
