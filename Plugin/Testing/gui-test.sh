# Sourced by the GUI tests (TestGuiFirstHour.sh, TestGuiRecipe.sh): the ParaView GUI under
# Xvfb playing one recorded test script, in a fresh private work folder. Needs `here`, the
# folder of Plugin/Testing, set by the test before it sources this file.

# gui_work_folder WORK FILE...: WORK made empty and private, with the named files of here.
gui_work_folder() {
  local work="$1"
  shift
  rm -rf "${work}"
  mkdir -p "${work}"
  chmod 700 "${work}" # XDG_RUNTIME_DIR must be private, or Qt warns
  local file
  for file in "$@"; do
    cp "${here}/${file}" "${work}/"
  done
}

# play_gui_script NAME PLUGINS DATA WORK SCRIPT: the GUI, with the plugins folder on
# PV_PLUGIN_PATH, plays here/SCRIPT and exits; its log is printed and its exit status left
# in `status` (the checks that follow judge it).
play_gui_script() {
  local name="$1" plugins="$2" data="$3" work="$4" script="$5"
  status=0
  PV_PLUGIN_PATH="${plugins}" CURVATURECYCLES_GUI_WORK="${work}" XDG_RUNTIME_DIR="${work}" \
    bash "${here}/run-under-xvfb.sh" \
    bash "${here}/../pvpython.sh" --exe paraview --dr \
    --data-directory="${data}" --test-directory="${work}" \
    --test-script="${here}/${script}" --exit > "${work}/paraview.log" 2>&1 || status=$?
  cat "${work}/paraview.log"
  echo "${name}: paraview exited with ${status}"
}
