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
  # The first hour of a new user in the real GUI (issue 14): GuiFirstHour.xml played by
  # paraview (Open, Filters > Curvature Cycles > each filter with Apply, Cycle Pairing through
  # its input dialog, the Color Map Editor), GuiFirstHourCheck.py in the GUI's Python shell
  # (visibility, colours and width of every output, the dialog's inputs, cycle and pair
  # colours on screen), the log (no "Could not create pixmap"), the toolbar icons of a picture
  # of the screen, and the view against Testing/Data/Baseline/gui-pairs.png.
  add_test(NAME CurvatureCycles.Plugin.GuiFirstHour
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestGuiFirstHour.sh"
      "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}"
      "${PROJECT_SOURCE_DIR}/Testing/Data" "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline"
      "${CMAKE_CURRENT_BINARY_DIR}/GuiFirstHour")
  set_tests_properties(CurvatureCycles.Plugin.GuiFirstHour PROPERTIES
    ENVIRONMENT "CURVATURECYCLES_PARAVIEW_PREFIX=${curvaturecycles_paraview_prefix}"
    TIMEOUT 300
    LABELS "paraview;gui")
  # The curvature-aware recipe of Plugin/README.md in the GUI (issue 12, item 4):
  # GuiRecipe.xml played by paraview (Open genus3.off, Curvature Cycles (all steps) with
  # Weighting Nearer Angle, Second Set None, Basis Method Combined, the panel's stage options
  # shown and hidden as they should be, with and without the gear, Apply), GuiRecipeCheck.py
  # in its Python shell (the cycles as 4-pixel tubes coloured by PairId, the surface kept, the
  # decomposition hidden, pair colours on screen, the stage options at the core's defaults),
  # the cycles against those of the command
  # line's `--curvature --json` on the same mesh (count, total length to 1e-9 relative, each
  # cycle's length and edge count), and the view against Testing/Data/Baseline/gui-recipe.png.
  # The command line is a program of the system-VTK build: CURVATURECYCLES_CLI names it
  # (CurvatureCycles.ParaViewPlugin passes its own); without it the test is disabled.
  set(CURVATURECYCLES_CLI "" CACHE FILEPATH
    "curvature-cycles of a system-VTK build, for CurvatureCycles.Plugin.GuiRecipe")
  add_test(NAME CurvatureCycles.Plugin.GuiRecipe
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestGuiRecipe.sh" "${CURVATURECYCLES_CLI}"
      "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}"
      "${PROJECT_SOURCE_DIR}/Testing/Data" "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline"
      "${CMAKE_CURRENT_BINARY_DIR}/GuiRecipe")
  set_tests_properties(CurvatureCycles.Plugin.GuiRecipe PROPERTIES
    ENVIRONMENT "CURVATURECYCLES_PARAVIEW_PREFIX=${curvaturecycles_paraview_prefix}"
    TIMEOUT 300
    LABELS "paraview;gui")
  if (NOT CURVATURECYCLES_CLI)
    message(STATUS "CURVATURECYCLES_CLI is not set: CurvatureCycles.Plugin.GuiRecipe is "
      "registered disabled (it compares the GUI with the command line of a system-VTK build)")
    set_tests_properties(CurvatureCycles.Plugin.GuiRecipe PROPERTIES DISABLED TRUE)
  endif ()
  # Examples/ParaView/paper_figures.py: the paper's figure types (Fig. 1, 2/4, 6, 7) as PNGs
  # with 400x300 panels (the README's), each checked to exist, have its size and not be blank
  # (TestPaperFigures.sh).
  add_test(NAME CurvatureCycles.Example.ParaView.paper_figures
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestPaperFigures.sh"
      "$<TARGET_FILE:CurvatureCycles>" "${PROJECT_SOURCE_DIR}/Testing/Data"
      "${CMAKE_CURRENT_BINARY_DIR}/PaperFigures")
  set_tests_properties(CurvatureCycles.Example.ParaView.paper_figures PROPERTIES
    ENVIRONMENT "${curvaturecycles_plugin_env}"
    FIXTURES_SETUP curvaturecycles_paper_figures
    TIMEOUT 300
    LABELS "paraview;example")
  # Image regression test of two of those figures against Testing/Data/Baseline/<figure>.png
  # (vtkImageDifference, thresholded error at most 10 as vtkRegressionTestImage). Fig. 1 and
  # Fig. 2/4 need no curvature frame (a breadth-first tree; edge lengths), so they change only
  # with the trees, the cycles and the rendering.
  add_test(NAME CurvatureCycles.Example.ParaView.paper_figures.Baseline
    COMMAND ${curvaturecycles_pvpython} "${CMAKE_CURRENT_SOURCE_DIR}/CompareBaselineImages.py"
      "${CMAKE_CURRENT_BINARY_DIR}/PaperFigures" "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline"
      fig1_cycles.png fig2_decomposition.png --threshold 10)
  set_tests_properties(CurvatureCycles.Example.ParaView.paper_figures.Baseline PROPERTIES
    ENVIRONMENT "${curvaturecycles_plugin_env}"
    FIXTURES_REQUIRED curvaturecycles_paper_figures
    TIMEOUT 120
    LABELS "paraview;example")
  # The example picture (Examples/ParaView): tubes colored by pair, one hue per pair.
  foreach (case IN ITEMS "torus.off|1" "genus3.off|3" "multi.vtp|3")
    string(REPLACE "|" ";" case "${case}")
    list(GET case 0 mesh)
    list(GET case 1 pairs)
    add_test(NAME CurvatureCycles.Example.ParaView.cycles_picture.${mesh}
      COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/TestCyclesPicture.sh"
        "$<TARGET_FILE:CurvatureCycles>" "${PROJECT_SOURCE_DIR}/Testing/Data/${mesh}" "${pairs}"
        "${CMAKE_CURRENT_BINARY_DIR}/Pictures/${mesh}.png")
    set_tests_properties(CurvatureCycles.Example.ParaView.cycles_picture.${mesh} PROPERTIES
      ENVIRONMENT "${curvaturecycles_plugin_env}"
      TIMEOUT 180
      LABELS "paraview;example")
  endforeach ()
else ()
  message(WARNING "xvfb-run not found: CurvatureCycles.Plugin.GuiLoad and the example "
    "pictures are not registered (apt-get install xvfb xauth).")
endif ()

# The pipeline under `mpiexec -np 2 pvbatch` against a serial pvpython run of the same
# script (issue 4, parallel ParaView). The serial reference asserts 2g cycles on its own.
add_test(NAME CurvatureCycles.Plugin.MPI.SerialReference
  COMMAND ${curvaturecycles_pvpython}
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginMPI.py"
    --plugin "$<TARGET_FILE:CurvatureCycles>"
    --data "${PROJECT_SOURCE_DIR}/Testing/Data"
    --write "${CMAKE_CURRENT_BINARY_DIR}/mpi-serial-reference.json")
set_tests_properties(CurvatureCycles.Plugin.MPI.SerialReference PROPERTIES
  ENVIRONMENT "${curvaturecycles_plugin_env}"
  FIXTURES_SETUP curvaturecycles_mpi_reference
  TIMEOUT 300
  LABELS "paraview;mpi")

# The frame and the weights compute per piece (the frame with ghost rings fetched from the
# other ranks), the cycles and the pairing gather onto rank 0 (Filters/Parallel/vtkCurvatureCyclesParallel.h):
# the 2-rank run must equal the serial one, as read (all on rank 0) and split over the ranks
# (Global Point And Cell Ids, RedistributeDataSet), per point, per cell and per cycle.
# -DCURVATURECYCLES_TEST_MPI=OFF registers it disabled (for a machine without a working mpiexec).
option(CURVATURECYCLES_TEST_MPI "Run the 2-rank pvbatch test of the plugin" ON)
add_test(NAME CurvatureCycles.Plugin.MPI
  COMMAND "${MPIEXEC_EXECUTABLE}" ${MPIEXEC_NUMPROC_FLAG} 2
    ${curvaturecycles_pvpython} --pvbatch
    "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginMPI.py"
    --plugin "$<TARGET_FILE:CurvatureCycles>"
    --data "${PROJECT_SOURCE_DIR}/Testing/Data"
    --compare "${CMAKE_CURRENT_BINARY_DIR}/mpi-serial-reference.json"
    --ranks 2)
set_tests_properties(CurvatureCycles.Plugin.MPI PROPERTIES
  # Open MPI refuses root and more ranks than cores unless told.
  ENVIRONMENT "${curvaturecycles_plugin_env};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1"
  FIXTURES_REQUIRED curvaturecycles_mpi_reference
  FAIL_REGULAR_EXPRESSION "ERR\\|"
  PROCESSORS 2
  TIMEOUT 300
  LABELS "paraview;mpi")
if (NOT CURVATURECYCLES_TEST_MPI)
  set_tests_properties(CurvatureCycles.Plugin.MPI PROPERTIES DISABLED TRUE)
endif ()
