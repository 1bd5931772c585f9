#!/usr/bin/env bash
# The curvature-aware recipe of Plugin/README.md in the real ParaView GUI (issue 12, item 4):
# the command line's `curvature-cycles MESH --curvature --json` on genus3.off first (cli.json),
# then the GUI, started under Xvfb with the plugin on PV_PLUGIN_PATH, plays GuiRecipe.xml
# (Open, Curvature Cycles (all steps) with Weighting Nearer Angle, Second Set None, Basis
# Method Combined, Apply) and runs GuiRecipeCheck.py in its Python shell. Then
# CheckGuiRecipe.py asserts what the GUI shows and that its cycles are the command line's,
# and CompareBaselineImages.py compares the view with Testing/Data/Baseline/gui-recipe.png
# (the picture of the recipe in Plugin/README.md).
#
#   TestGuiRecipe.sh <curvature-cycles> <plugins folder> <data folder> <baseline folder> <work folder>
set -euo pipefail
cli="$1" plugins="$2" data="$3" baselines="$4" work="$5"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "${here}/gui-test.sh"

gui_work_folder "${work}" GuiChecks.py GuiRecipeCheck.py GuiWaitForGrab.py GrabScreen.py

# The command line runs on the system VTK: keep ParaView's libraries out of its way.
env -u LD_LIBRARY_PATH -u PYTHONPATH "${cli}" "${data}/genus3.off" --curvature --json \
  > "${work}/cli.json"

play_gui_script TestGuiRecipe "${plugins}" "${data}" "${work}" GuiRecipe.xml

/usr/bin/python3 "${here}/CheckGuiRecipe.py" "${work}" "${status}"
bash "${here}/../pvpython.sh" "${here}/CompareBaselineImages.py" "${work}" "${baselines}" \
  gui-recipe.png --threshold 10
