#!/usr/bin/env bash
# The curvature-aware recipe of Plugin/README.md in the real ParaView GUI (issue 12, item 4):
# the command line's `curvature-cycles MESH --curvature --json` on genus3.off first (cli.json),
# then the GUI, started under Xvfb with the plugin on PV_PLUGIN_PATH, plays GuiRecipe.xml
# (Open, Curvature Cycles (all steps) with Weighting Nearer Angle, Second Set None, Basis
# Method Shortest, Apply) and runs GuiRecipeCheck.py in its Python shell. Then
# CheckGuiRecipe.py asserts what the GUI shows and that its cycles are the command line's,
# and CompareBaselineImages.py compares the view with Testing/Data/Baseline/gui-recipe.png
# (the picture of the recipe in Plugin/README.md).
#
#   TestGuiRecipe.sh <curvature-cycles> <plugins folder> <data folder> <baseline folder> <work folder>
set -euo pipefail
cli="$1"
plugins="$2"
data="$3"
baselines="$4"
work="$5"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

rm -rf "${work}"
mkdir -p "${work}"
chmod 700 "${work}" # XDG_RUNTIME_DIR must be private, or Qt warns
cp "${here}/GuiChecks.py" "${here}/GuiRecipeCheck.py" "${here}/GuiWaitForGrab.py" \
  "${here}/GrabScreen.py" "${work}/"

# The command line runs on the system VTK: keep ParaView's libraries out of its way.
env -u LD_LIBRARY_PATH -u PYTHONPATH "${cli}" "${data}/genus3.off" --curvature --json \
  > "${work}/cli.json"

status=0
PV_PLUGIN_PATH="${plugins}" CURVATURECYCLES_GUI_WORK="${work}" XDG_RUNTIME_DIR="${work}" \
  bash "${here}/run-under-xvfb.sh" \
  bash "${here}/../pvpython.sh" --exe paraview --dr \
  --data-directory="${data}" --test-directory="${work}" \
  --test-script="${here}/GuiRecipe.xml" --exit > "${work}/paraview.log" 2>&1 || status=$?
cat "${work}/paraview.log"
echo "TestGuiRecipe: paraview exited with ${status}"

/usr/bin/python3 "${here}/CheckGuiRecipe.py" "${work}" "${status}"
bash "${here}/../pvpython.sh" "${here}/CompareBaselineImages.py" "${work}" "${baselines}" \
  gui-recipe.png --threshold 10
