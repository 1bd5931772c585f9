# 3.13: add_link_options (CURVATURECYCLES_SANITIZE) and hexadecimal numbers in math(EXPR)
# (Testing/Cxx), both new in 3.13; the rest, VTK 9.1's and ParaView 5.11's module API
# (their packages refuse CMake < 3.12) and FindPython3 included, needs 3.12. The tests need
# 3.20 tools (checked below, with BUILD_TESTING).
cmake_minimum_required(VERSION 3.13)
project(CurvatureCycles VERSION 0.1.0 LANGUAGES C CXX)

# CurvatureCycles: fundamental cycles of surface meshes guided by edge weights
# (Diaz-Gutierrez, Eppstein, Gopi, "Curvature Aware Fundamental Cycles").
#
# Two builds from one source tree:
#  - default: the VTK module against the system VTK (Debian libvtk9-dev, VTK 9.1), its
#    Python wrapping (package `curvaturecycles`), the command-line tool and the tests;
#  - CURVATURECYCLES_PARAVIEW_PLUGIN=ON: the module rebuilt against ParaView's own VTK and
#    packaged as a ParaView plugin (see Plugin/README.md). Never both in one configure.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries (needed by the Python wrapping)" ON)
option(BUILD_TESTING "Build the tests" ON)
option(CURVATURECYCLES_PARAVIEW_PLUGIN "Build the ParaView plugin instead of the system-VTK module" OFF)
option(CURVATURECYCLES_WARNINGS_AS_ERRORS "Treat compiler warnings in the project's files as errors" OFF)
option(CURVATURECYCLES_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Warnings for the project's own targets only (VTK headers are system headers).
set(curvaturecycles_warning_flags -Wall -Wextra)
if (CURVATURECYCLES_WARNINGS_AS_ERRORS)
  list(APPEND curvaturecycles_warning_flags -Werror)
endif ()
if (CURVATURECYCLES_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif ()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The VTK-free algorithm core (Filters/Core): CurvatureCycles::Core, linked by the module,
# the tools and the tests.
add_subdirectory(Filters/Core)

if (CURVATURECYCLES_PARAVIEW_PLUGIN)
  include("${CMAKE_CURRENT_SOURCE_DIR}/Plugin/ParaViewBuild.cmake")
  return()
endif ()

# VTK's Python bindings live in Debian's /usr/bin/python3, not in the python3 first on PATH.
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python with VTK's bindings")
endif ()
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonSystem CommonComputationalGeometry
  ParallelCore
  FiltersCore FiltersSources FiltersGeneral
  IOCore IOXML IOLegacy IOGeometry IOPLY IOImage
  RenderingCore RenderingOpenGL2
  TestingCore
  WrappingPythonCore)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Where the Python package `curvaturecycles` goes (Filters/Python), known before the tests
# that put it on PYTHONPATH are declared.
set(curvaturecycles_python_destination "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
set(CURVATURECYCLES_PYTHONPATH "${CMAKE_BINARY_DIR}/${curvaturecycles_python_destination}")
# The CMake package's folder (installed, and the same below the build tree): the module's
# targets (vtk_module_build), the wrapping's (Filters/Python), the config (CMake/).
set(curvaturecycles_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/CurvatureCycles")

if (BUILD_TESTING)
  # Two tests run this CMake's own tools on a nested build: Example-Cxx-Installed runs
  # `cmake --install` (3.15), CurvatureCycles.ParaViewPlugin runs `ctest --test-dir` (3.20,
  # as does the README's test command).
  if (CMAKE_VERSION VERSION_LESS "3.20")
    message(FATAL_ERROR "The tests need CMake 3.20 or newer (this is ${CMAKE_VERSION}): "
      "configure with -DBUILD_TESTING=OFF to build the module, the wrapping and the tool only.")
  endif ()
  include(CTest)
  include("${VTK_DIR}/vtkModuleTesting.cmake")
endif ()

# The module CurvatureCycles::Filters: Filters/vtk.module, beside the Filters/CMakeLists.txt
# that builds it, as in VTK's Examples/Modules/Wrapping (module/vtk.module). vtk_module_build
# enters the folder of each vtk.module with add_subdirectory("${CMAKE_SOURCE_DIR}/<rel>"
# "${CMAKE_BINARY_DIR}/<rel>"), <rel> being that folder relative to CMAKE_SOURCE_DIR, with no
# option for either folder. A vtk.module at the top makes <rel> empty: CMake refuses to add
# the top folder into its own binary folder ("The binary directory ... is already used to
# build a source directory"), with VTK 9.1 and with ParaView 5.11's VTK 9.2 (whose
# paraview_add_plugin MODULE_FILES calls the same vtk_module_build). The ways around it
# (shadowing CMAKE_BINARY_DIR around vtk_module_build, a copy of vtk.module in the build tree)
# depend on how vtkModule.cmake computes these folders, not on its documented API (issue 15).
#
# The module's tests live in the top-level Testing/: TEST_DIRECTORY_NAME, the testing folder
# vtk_module_build looks for in each module's folder, is "../Testing", relative to Filters/.
# vtk_module_build enters it as the module's testing directory (binary folder <build>/Testing),
# so the VTK test functions (vtk_add_test_cxx) work there as in any VTK module's Testing/.
# TEST_OUTPUT_DIRECTORY is given: its default, ${CMAKE_BINARY_DIR}/${TEST_DIRECTORY_NAME}/Temporary,
# would be outside the build tree.
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES CurvatureCycles::Filters
  PROVIDES_MODULES curvaturecycles_modules
  ENABLE_TESTS "${BUILD_TESTING}")

vtk_module_build(
  MODULES ${curvaturecycles_modules}
  INSTALL_EXPORT CurvatureCycles
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/curvaturecycles"
  CMAKE_DESTINATION "${curvaturecycles_cmake_destination}"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/CurvatureCycles"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/CurvatureCycles"
  TEST_DIRECTORY_NAME "../Testing"
  TEST_DATA_TARGET CurvatureCyclesData
  TEST_INPUT_DATA_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Data"
  TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary"
  VERSION "${PROJECT_VERSION}"
  SOVERSION "1")

# Python wrapping: the package `curvaturecycles` under build/lib/python3/dist-packages.
include("${CMAKE_CURRENT_SOURCE_DIR}/Filters/Python/CurvatureCyclesPython.cmake")

add_subdirectory(Filters/CLI)

include("${CMAKE_CURRENT_SOURCE_DIR}/CMake/CurvatureCyclesPackage.cmake")

if (BUILD_TESTING)
  add_subdirectory(Examples)
endif ()
