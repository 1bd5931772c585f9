#!/usr/bin/env bash
# The first hour of a new user in the real ParaView GUI (issue 14): the GUI, started under
# Xvfb with the plugin on PV_PLUGIN_PATH, plays GuiFirstHour.xml (Open, the three filters
# from Filters > Curvature Cycles with Apply after each, Cycle Pairing through its input
# dialog, the Color Map Editor) and runs GuiFirstHourCheck.py twice in its Python shell. Then
# CheckGuiFirstHour.py asserts what a user would see, and CompareBaselineImages.py compares
# the view with the pairs against Testing/Data/Baseline/gui-pairs.png.
#
#   TestGuiFirstHour.sh <plugins folder> <data folder> <baseline folder> <work folder>
set -euo pipefail
plugins="$1"
data="$2"
baselines="$3"
work="$4"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

rm -rf "${work}"
mkdir -p "${work}"
chmod 700 "${work}" # XDG_RUNTIME_DIR must be private, or Qt warns
cp "${here}/GuiChecks.py" "${here}/GuiFirstHourCheck.py" "${here}/GuiWaitForGrab.py" "${here}/GrabScreen.py" "${work}/"

status=0
PV_PLUGIN_PATH="${plugins}" CURVATURECYCLES_GUI_WORK="${work}" XDG_RUNTIME_DIR="${work}" \
  bash "${here}/run-under-xvfb.sh" \
  bash "${here}/../pvpython.sh" --exe paraview --dr \
  --data-directory="${data}" --test-directory="${work}" \
  --test-script="${here}/GuiFirstHour.xml" --exit > "${work}/paraview.log" 2>&1 || status=$?
cat "${work}/paraview.log"
echo "TestGuiFirstHour: paraview exited with ${status}"

/usr/bin/python3 "${here}/CheckGuiFirstHour.py" "${work}" "${status}"
bash "${here}/../pvpython.sh" "${here}/CompareBaselineImages.py" "${work}" "${baselines}" \
  gui-pairs.png --threshold 10
