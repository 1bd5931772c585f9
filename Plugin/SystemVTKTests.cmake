# Included by the system-VTK configure (the default build) when BUILD_TESTING is ON.
#
# Registers the whole ParaView plugin check as one CTest test, so the README's single `ctest`
# covers the plugin: Plugin/build-and-test-plugin.sh makes (or reuses) the private ParaView
# 5.11 prefix under ~/.cache/curvaturecycles, configures and builds the plugin in
# <build>/plugin against it (a configure of its own: ParaView brings its own VTK 9.2), and
# runs the plugin's pvpython/pvbatch tests there.
option(CURVATURECYCLES_TEST_PARAVIEW_PLUGIN
  "Add a test that builds the ParaView plugin in <build>/plugin and runs its tests" ON)

if (CURVATURECYCLES_TEST_PARAVIEW_PLUGIN)
  add_test(NAME CurvatureCycles.ParaViewPlugin
    COMMAND bash "${PROJECT_SOURCE_DIR}/Plugin/build-and-test-plugin.sh"
      "${CMAKE_BINARY_DIR}/plugin")
  set_tests_properties(CurvatureCycles.ParaViewPlugin PROPERTIES
    # A cold run unpacks ~670 MB and compiles the module once more: minutes, not seconds.
    TIMEOUT 3600
    # It builds with two jobs of its own; running it beside other tests oversubscribes.
    RUN_SERIAL TRUE
    LABELS "paraview;plugin"
    # The command line of this build: the plugin's GuiRecipe test compares the GUI's
    # curvature-aware cycles with its --curvature output.
    ENVIRONMENT "CMAKE=${CMAKE_COMMAND};CTEST=${CMAKE_CTEST_COMMAND};CURVATURECYCLES_CLI=$<TARGET_FILE:curvature-cycles>")
endif ()
