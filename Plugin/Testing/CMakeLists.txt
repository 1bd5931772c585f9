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
