# Python tests: the wrapped filters from /usr/bin/python3, and the command-line tool.
# curvaturecycles_add_python_test(NAME SCRIPT [ARGS...]) runs SCRIPT with the build tree's
# package and Testing/Meshes (mesh_makers.py, the tests' code-made meshes) on PYTHONPATH, the bundled data in CURVATURECYCLES_DATA and the CLI in
# CURVATURECYCLES_CLI.
function (curvaturecycles_add_python_test name script)
  add_test(NAME Python-${name}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${script}" ${ARGN})
  set_tests_properties(Python-${name} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CURVATURECYCLES_PYTHONPATH}:${PROJECT_SOURCE_DIR}/Testing/Meshes;CURVATURECYCLES_DATA=${CMAKE_SOURCE_DIR}/Testing/Data;CURVATURECYCLES_CLI=$<TARGET_FILE:curvature-cycles>;CURVATURECYCLES_TMP=${CMAKE_CURRENT_BINARY_DIR}")
endfunction ()

curvaturecycles_add_python_test(FundamentalCycles TestFundamentalCycles.py)
curvaturecycles_add_python_test(CommandLine TestCommandLine.py)
curvaturecycles_add_python_test(CurvatureFrame TestCurvatureFramePython.py)
curvaturecycles_add_python_test(CurvatureCommandLine TestCurvatureCommandLine.py)
# The cross field's diagnostics in the CLI report, against the filter and the topology (issue 12).
curvaturecycles_add_python_test(CrossFieldCommandLine TestCrossFieldCommandLine.py)
curvaturecycles_add_python_test(CyclePairing TestCyclePairing.py)
curvaturecycles_add_python_test(CurvatureCyclesFilter TestCurvatureCyclesFilter.py)
curvaturecycles_add_python_test(Determinism TestDeterminism.py)
# curvature-cycles --png without a display and under xvfb-run (125: no xvfb-run, skipped).
curvaturecycles_add_python_test(CliPicture TestCliPicture.py)
set_tests_properties(Python-CliPicture PROPERTIES SKIP_RETURN_CODE 125 TIMEOUT 300)
# The plugin's XMLs against the filter headers and the core defaults, and the array names
# against Filters/Core/ArrayNames.h (plain Python; the plugin test runs it too).
add_test(NAME Python-ServerManagerXML
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Plugin/Testing/TestServerManagerXML.py"
    "${PROJECT_SOURCE_DIR}")
curvaturecycles_add_python_test(ClassSummaries TestClassSummaries.py "${CMAKE_SOURCE_DIR}")
curvaturecycles_add_python_test(LoopFilters TestLoopFilters.py)
curvaturecycles_add_python_test(LoopsCommandLine TestLoopsCommandLine.py)
# --basis shortest against a brute-force oracle on generated meshes (make-test-mesh).
curvaturecycles_add_python_test(ShortestBasisCommandLine TestShortestBasisCommandLine.py)
set_property(TEST Python-ShortestBasisCommandLine APPEND PROPERTY
  ENVIRONMENT "CURVATURECYCLES_MAKE_TEST_MESH=$<TARGET_FILE:make-test-mesh>")
curvaturecycles_add_python_test(ShortestBasisFilter TestShortestBasisFilter.py)
