# Every example is run by CTest, the way a user would run it.
#  - Examples/Python: scripts run with /usr/bin/python3 and the build tree's package;
#  - Examples/Cxx: a standalone CMake project built against the *installed* module
#    (cmake --install into <build>/example-install, then find_package(CurvatureCycles)).
set(python_examples
  fundamental_cycles.py
  curvature_pipeline.py
  )
foreach (example IN LISTS python_examples)
  add_test(NAME Example-Python-${example}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/${example}"
      "${CMAKE_SOURCE_DIR}/Testing/Data/genus3.off" "${CMAKE_CURRENT_BINARY_DIR}/${example}.vtp")
  set_tests_properties(Example-Python-${example} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CURVATURECYCLES_PYTHONPATH}")
endforeach ()

add_test(NAME Example-Cxx-Installed
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Cxx/build-against-install.sh"
    "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/example-install"
    "${CMAKE_SOURCE_DIR}/Testing/Data")
set_tests_properties(Example-Cxx-Installed PROPERTIES
  ENVIRONMENT "CMAKE=${CMAKE_COMMAND};PYTHON=${Python3_EXECUTABLE}"
  TIMEOUT 900)
