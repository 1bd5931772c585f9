"""Asserts what TestGuiFirstHour.sh's run of the ParaView GUI left in its folder:

- paraview played GuiFirstHour.xml to its end (exit status 0, "Success =  true"), so every
  menu entry it used exists (Filters > Curvature Cycles > each filter, in the menu that
  CurvatureCyclesMenu.xml makes) and the Cycle Pairing input dialog opened;
- both steps of GuiFirstHourCheck.py ran in the GUI and found nothing wrong (gui-checks.json:
  visibility, colouring and width of every output, the dialog's inputs, at least two cycle and
  two pair colours on screen);
- the log has no "Could not create pixmap" line (Qt without its SVG plugin);
- the toolbars of the whole-screen picture (screen-pairs.png) show their icons: at least
  ICON_PIXELS saturated pixels in the toolbar rows. Measured at 1024x768: 3323 with
  libqt5svg5, 289 without it (the only icons left are the few PNG ones).

    /usr/bin/python3 CheckGuiFirstHour.py <work folder> <paraview exit status>
"""

import json
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

# The tests' one checker (Testing/Python/checker.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "Testing", "Python"))
from checker import Checker  # noqa: E402

ICON_PIXELS = 1500
TOOLBAR_ROWS = (25, 140)  # below the menu bar, above the docks, at 1024x768


def toolbar_icon_pixels(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    width, height, _ = reader.GetOutput().GetDimensions()
    rgb = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
    rows = rgb.reshape(height, width, 3)[::-1][TOOLBAR_ROWS[0]:TOOLBAR_ROWS[1]] / 255.0
    high, low = rows.max(axis=2), rows.min(axis=2)
    saturation = (high - low) / np.maximum(high, 1e-6)
    return int(((saturation > 0.4) & (high > 0.3)).sum())


def main(work, status):
    check = Checker("CheckGuiFirstHour.py")
    log = open(os.path.join(work, "paraview.log"), errors="replace").read()
    check(status == 0 and "Success =  true" in log,
          "paraview did not play GuiFirstHour.xml to its end (exit status %d; see the log "
          "above for the event that failed)" % status)
    pixmaps = [line for line in log.splitlines() if "Could not create pixmap" in line]
    check(not pixmaps, "%d 'Could not create pixmap' lines (install libqt5svg5: "
          "Plugin/setup-paraview.sh), first: %s" % (len(pixmaps), pixmaps[0] if pixmaps else ""))

    report_path = os.path.join(work, "gui-checks.json")
    report = json.load(open(report_path)) if os.path.exists(report_path) else {}
    for step in ("cycles", "pairs"):
        if not check(step in report,
                     "GuiFirstHourCheck.py did not run (or failed) for step %s" % step):
            continue
        for failure in report[step]["failures"]:
            check(False, "%s: %s" % (step, failure))
        print("step %s: colour pixels per value %s" % (step, report[step]["colour_pixels"]))

    screen = os.path.join(work, "screen-pairs.png")
    if check(os.path.exists(screen), "no picture of the screen (%s)" % screen):
        icons = toolbar_icon_pixels(screen)
        print("toolbar icon pixels in %s: %d (at least %d)" % (screen, icons, ICON_PIXELS))
        check(icons >= ICON_PIXELS, "the toolbars show %d icon pixels, expected at least %d: "
              "blank icons (Qt's SVG plugin, libqt5svg5, missing?)" % (icons, ICON_PIXELS))

    if not check.failures:
        print("the GUI shows the surface, the cycles coloured by CycleId and the pairs by "
              "PairId as tubes, no per-edge wireframe, and its icons")
    return check.result()


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], int(sys.argv[2])))
