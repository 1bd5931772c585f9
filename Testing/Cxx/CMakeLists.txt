# Tests of the VTK filters, registered the VTK way (vtk_add_test_cxx, one driver).
# The test names read CurvatureCycles::FiltersCxx-<Test>, as VTK's own module tests do.
include(ExternalData)
# All data is in the source tree; the object store only satisfies ExternalData (no downloads).
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
set(_vtk_build_test CurvatureCycles::Filters)
set(_vtk_build_TEST_DATA_TARGET CurvatureCyclesData)
set(_vtk_build_TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Data")
set(_vtk_build_TEST_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${_vtk_build_TEST_OUTPUT_DIRECTORY}")

set(cxx_tests
  TestCurvatureEdgeWeights.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestCurvatureFrameFilter.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestCyclePairingFilter.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestFundamentalCyclesFilter.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestOFFReader.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestBadInput.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  )
vtk_add_test_cxx(CurvatureCyclesCxxTests tests ${cxx_tests})
vtk_test_cxx_executable(CurvatureCyclesCxxTests tests
  "${CMAKE_SOURCE_DIR}/Filters/vtkCurvatureCyclesConversion.cxx")
target_link_libraries(CurvatureCyclesCxxTests PRIVATE CurvatureCyclesCore)
target_compile_definitions(CurvatureCyclesCxxTests PRIVATE
  "CURVATURECYCLES_TEST_DATA_DIR=\"${CMAKE_SOURCE_DIR}/Testing/Data\""
  "CURVATURECYCLES_TEST_OUTPUT_DIR=\"${_vtk_build_TEST_OUTPUT_DIRECTORY}\"")
target_include_directories(CurvatureCyclesCxxTests PRIVATE
  "${CMAKE_SOURCE_DIR}/Filters" "${CMAKE_SOURCE_DIR}/Testing/Core")
target_compile_options(CurvatureCyclesCxxTests PRIVATE ${curvaturecycles_warning_flags})
ExternalData_add_target(CurvatureCyclesData)
