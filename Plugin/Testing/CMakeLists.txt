# Tests of the ParaView plugin, run by pvpython/pvbatch of the ParaView this configure found.
# Plugin/pvpython.sh sets LD_LIBRARY_PATH and PYTHONPATH for that ParaView's prefix (the
# private one of Plugin/setup-paraview.sh, or /usr for an ordinary installation).
get_filename_component(curvaturecycles_paraview_prefix "${ParaView_DIR}/../../../../.." ABSOLUTE)
set(curvaturecycles_pvpython bash "${PROJECT_SOURCE_DIR}/Plugin/pvpython.sh")
set(curvaturecycles_plugin_env
  "CURVATURECYCLES_PARAVIEW_PREFIX=${curvaturecycles_paraview_prefix}"
  # Keep the tests off any display and off the user's ParaView settings.
  "DISPLAY="
  "PV_SETTINGS_USER_DIR=${CMAKE_CURRENT_BINARY_DIR}/settings")

add_test(NAME CurvatureCycles.Plugin.Pipeline
  COMMAND ${curvaturecycles_pvpython}
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginPipeline.py"
    --plugin "$<TARGET_FILE:CurvatureCycles>"
    --data "${PROJECT_SOURCE_DIR}/Testing/Data")
set_tests_properties(CurvatureCycles.Plugin.Pipeline PROPERTIES
  ENVIRONMENT "${curvaturecycles_plugin_env}"
  TIMEOUT 300
  LABELS "paraview")

# The XMLs against the filter headers: every setter has a documented property (plain Python).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME CurvatureCycles.Plugin.ServerManagerXML
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestServerManagerXML.py"
    "${PROJECT_SOURCE_DIR}")
set_tests_properties(CurvatureCycles.Plugin.ServerManagerXML PROPERTIES
  TIMEOUT 60
  LABELS "paraview")

# The GUI finds the plugin through PV_PLUGIN_PATH (needs xvfb-run; Utilities/setup.sh
# installs xvfb).
find_program(CURVATURECYCLES_XVFB_RUN xvfb-run)
if (CURVATURECYCLES_XVFB_RUN)
  add_test(NAME CurvatureCycles.Plugin.GuiLoad
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestGuiLoad.sh"
      "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}"
      "${CMAKE_CURRENT_BINARY_DIR}/GuiLoad")
  set_tests_properties(CurvatureCycles.Plugin.GuiLoad PROPERTIES
    ENVIRONMENT "CURVATURECYCLES_PARAVIEW_PREFIX=${curvaturecycles_paraview_prefix}"
    TIMEOUT 180
    LABELS "paraview")
else ()
  message(WARNING "xvfb-run not found: CurvatureCycles.Plugin.GuiLoad is not registered "
    "(apt-get install xvfb xauth).")
endif ()
