# A standalone project using an installed CurvatureCycles, as a user's own code would:
#   cmake -S Examples/Cxx -B example-build -DCurvatureCycles_DIR=<prefix>/lib/cmake/CurvatureCycles
#   cmake --build example-build && example-build/FundamentalCyclesExample mesh.off
cmake_minimum_required(VERSION 3.12)
project(CurvatureCyclesExample LANGUAGES CXX)

find_package(CurvatureCycles REQUIRED)
# The installed Python package's folder, for a PYTHONPATH (build-against-install.sh checks it).
message(STATUS "CurvatureCycles_PYTHONPATH: ${CurvatureCycles_PYTHONPATH}")
find_package(VTK REQUIRED COMPONENTS CommonCore IOXML)

add_executable(FundamentalCyclesExample FundamentalCyclesExample.cxx)
target_link_libraries(FundamentalCyclesExample PRIVATE CurvatureCycles::Filters VTK::IOXML)
vtk_module_autoinit(TARGETS FundamentalCyclesExample MODULES CurvatureCycles::Filters VTK::IOXML)

# The full curvature pipeline: frame -> edge weights -> cycles (min and max) -> merge.
add_executable(CurvaturePipelineExample CurvaturePipelineExample.cxx)
target_link_libraries(CurvaturePipelineExample PRIVATE CurvatureCycles::Filters VTK::IOXML)
vtk_module_autoinit(TARGETS CurvaturePipelineExample MODULES CurvatureCycles::Filters VTK::IOXML)

# The VTK-free core alone (CurvatureCycles::Core): no VTK target, no autoinit.
add_executable(CoreCyclesExample CoreCyclesExample.cxx)
target_link_libraries(CoreCyclesExample PRIVATE CurvatureCycles::Core)
