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
plugins="$1" data="$2" baselines="$3" work="$4"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "${here}/gui-test.sh"

gui_work_folder "${work}" GuiChecks.py GuiFirstHourCheck.py GuiWaitForGrab.py GrabScreen.py
play_gui_script TestGuiFirstHour "${plugins}" "${data}" "${work}" GuiFirstHour.xml

/usr/bin/python3 "${here}/CheckGuiFirstHour.py" "${work}" "${status}"
bash "${here}/../pvpython.sh" "${here}/CompareBaselineImages.py" "${work}" "${baselines}" \
  gui-pairs.png --threshold 10
