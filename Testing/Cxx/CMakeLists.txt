# Tests of the VTK filters, registered the VTK way (vtk_add_test_cxx, one driver). This is
# the module's testing directory's Cxx/, as in a VTK module, entered through vtk_module_build
# (the top-level CMakeLists.txt): the test names read CurvatureCycles::FiltersCxx-<Test>, the
# driver links the module and its test dependencies (Filters/vtk.module, TEST_DEPENDS).
# All data is in the source tree; the object store only satisfies ExternalData (no downloads).
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
# The TEST_OUTPUT_DIRECTORY given to vtk_module_build (the -T of every test).
set(curvaturecycles_test_output "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${curvaturecycles_test_output}")

set(cxx_tests
  TestCurvatureEdgeWeights.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestCurvatureFrameFilter.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestCyclePairingFilter.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestFundamentalCyclesFilter.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestOFFReader.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestSurfaceReaders.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestBadInput.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestCycleAlignment.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestCurvatureCyclesChain.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestCurvatureCyclesFilter.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestHandleTunnelLoopsFilter.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestRemoveSmallHandlesFilter.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestCutToDiskFilter.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  TestLoopFiltersBadInput.cxx,NO_DATA,NO_VALID,NO_OUTPUT
  )
vtk_add_test_cxx(CurvatureCyclesCxxTests tests ${cxx_tests})
vtk_test_cxx_executable(CurvatureCyclesCxxTests tests)
target_link_libraries(CurvatureCyclesCxxTests PRIVATE CurvatureCycles::Core CurvatureCyclesTestMeshes)
target_compile_definitions(CurvatureCyclesCxxTests PRIVATE
  "CURVATURECYCLES_TEST_DATA_DIR=\"${CMAKE_SOURCE_DIR}/Testing/Data\""
  "CURVATURECYCLES_TEST_OUTPUT_DIR=\"${curvaturecycles_test_output}\"")
target_include_directories(CurvatureCyclesCxxTests PRIVATE "${CMAKE_SOURCE_DIR}/Testing/Core")
target_compile_options(CurvatureCyclesCxxTests PRIVATE ${curvaturecycles_warning_flags})

# Image regression tests: vtkRegressionTestImage against Testing/Data/Baseline/<Test>.png.
# TestCyclesPicture draws the scene of curvature-cycles --png (Filters/CLI/CliRender.cxx).
# Debian's VTK renders through X only, so the tests run under xvfb-run; without it they are
# skipped (return code 125, as VTK's skipped tests). vtk_add_test_cxx has no public way to
# put a command in front of the test, so these are declared as it declares them: the
# driver of vtk_test_cxx_executable, ExternalData_add_test with the baseline as DATA{}, the
# same name, -T and -V, and VTK's failure patterns.
find_package(VTK 9.1 REQUIRED COMPONENTS TestingRendering RenderingOpenGL2 RenderingCore IOImage
  RenderingFreeType)
find_program(CURVATURECYCLES_XVFB_RUN xvfb-run)
if (CURVATURECYCLES_XVFB_RUN)
  # -noreset: an X server resets when its last client disconnects, and VTK aborts when it
  # connects during the reset ("bad X server connection"). xvfb-run -a searches for a free
  # display from 99 up, as every other xvfb-run on a shared machine does: start the search
  # at a number of this build directory.
  string(MD5 curvaturecycles_build_hash "${CMAKE_BINARY_DIR}")
  string(SUBSTRING "${curvaturecycles_build_hash}" 0 3 curvaturecycles_build_hash)
  math(EXPR curvaturecycles_xvfb_first "200 + 0x${curvaturecycles_build_hash} % 700")
  set(curvaturecycles_display "${CURVATURECYCLES_XVFB_RUN}" -n ${curvaturecycles_xvfb_first} -a
    -s "-screen 0 1024x768x24 -noreset")
else ()
  message(WARNING "xvfb-run not found: the image tests will be skipped (apt-get install xvfb xauth)")
  # No ';' in the script: the command goes through CMake lists.
  set(curvaturecycles_display bash -c
    "echo 'xvfb-run not found (apt-get install xvfb xauth): image test skipped' >&2 && exit 125"
    skipped)
endif ()
# TestPictureViews: curvature-cycles --png shows every cycle (its views against a z-buffer
# oracle; no baseline).
set(image_tests TestCyclesPicture.cxx TestDecompositionPicture.cxx TestPictureViews.cxx)
vtk_test_cxx_executable(CurvatureCyclesImageTests image_tests RENDERING_FACTORY
  "${CMAKE_SOURCE_DIR}/Filters/CLI/CliRender.cxx")
target_link_libraries(CurvatureCyclesImageTests PRIVATE CurvatureCycles::Core CurvatureCyclesTestMeshes
  VTK::TestingRendering VTK::RenderingOpenGL2 VTK::RenderingCore VTK::IOImage VTK::IOXML
  VTK::IOGeometry VTK::IOPLY VTK::RenderingFreeType)
vtk_module_autoinit(TARGETS CurvatureCyclesImageTests MODULES VTK::RenderingOpenGL2
  VTK::RenderingFreeType)
target_compile_definitions(CurvatureCyclesImageTests PRIVATE
  "CURVATURECYCLES_TEST_DATA_DIR=\"${CMAKE_SOURCE_DIR}/Testing/Data\"")
target_include_directories(CurvatureCyclesImageTests PRIVATE
  "${CMAKE_SOURCE_DIR}/Filters/CLI" "${CMAKE_SOURCE_DIR}/Testing/Core")
target_compile_options(CurvatureCyclesImageTests PRIVATE ${curvaturecycles_warning_flags})
# Utilities/sanitize.sh runs them at -O1 under ASan + UBSan on Mesa's software OpenGL:
# TestPictureViews (every cycle of two CAD parts in up to six views) then takes minutes.
set(curvaturecycles_image_timeout 120)
if (CURVATURECYCLES_SANITIZE)
  set(curvaturecycles_image_timeout 900)
endif ()
foreach (test IN ITEMS TestCyclesPicture TestDecompositionPicture TestPictureViews)
  set(baseline)
  if (NOT test STREQUAL "TestPictureViews")
    set(baseline -V "DATA{${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/${test}.png,:}")
  endif ()
  ExternalData_add_test(CurvatureCyclesData
    NAME CurvatureCycles::FiltersCxx-${test}
    COMMAND ${curvaturecycles_display} "$<TARGET_FILE:CurvatureCyclesImageTests>" ${test}
      -T "${curvaturecycles_test_output}" ${baseline})
  set_tests_properties(CurvatureCycles::FiltersCxx-${test} PROPERTIES
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;instance(s)? still around;Failed Image Test;DartMeasurement name=.ImageNotFound"
    SKIP_RETURN_CODE 125
    LABELS "CurvatureCycles::Filters"
    # xvfb-run -a picks a free display by trial: one image test at a time.
    RESOURCE_LOCK curvaturecycles_xvfb
    TIMEOUT ${curvaturecycles_image_timeout})
endforeach ()
# After every test that names DATA{} files.
ExternalData_add_target(CurvatureCyclesData)
