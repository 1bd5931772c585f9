"""Run inside the ParaView GUI's Python shell by GuiFirstHour.xml (twice): checks what the GUI
shows after Apply, on the GUI's own proxies, representations and view.

Step "cycles" (after Open, Curvature Frame, Curvature Edge Weights, Fundamental Cycles):
- the surface (Weighted Surface) is visible, the reader's and the frame's outputs are not;
- Edge Lines and Decomposition (one line per mesh edge) have no representation (not shown);
- the cycles are shown, coloured by the cell array CycleId, as lines at least 3 pixels wide
  or drawn as tubes;
- at least two cycle colours are on screen, counted in a screenshot of the view (without its
  colour legend) against the colours the view's colour map gives each CycleId.

Step "pairs" (after Cycle Pairing, with the cycles selected in the Pipeline Browser and the
reader picked as Surface in the input dialog):
- the dialog gave the selected cycles to Cycles and the reader to Surface;
- the pairs are shown, coloured by PairId, thick; the surface is still visible;
- at least two pair colours are on screen (the same count, against PairId's colour map).

Each step saves the view as the user sees it (gui-<step>.png, with the legend), writes its
findings to gui-checks.json and starts GrabScreen.py, which takes a picture of the whole
screen (screen-<step>.png) while the GUI repaints. TestGuiFirstHour.sh then asserts.
The folder is CURVATURECYCLES_GUI_WORK.
"""

import os
import sys

from paraview.simple import FindSource, GetActiveView, GetSources

# The shared checks (GuiChecks.py), copied next to this script by the test.
sys.path.insert(0, os.environ["CURVATURECYCLES_GUI_WORK"])
from GuiChecks import WORK, check_colours_on_screen, check_hidden  # noqa: E402
from GuiChecks import check_thick_and_coloured, describe, report_and_grab, save_view  # noqa: E402


def main():
    view = GetActiveView()
    step = "pairs" if FindSource("CyclePairing1") is not None else "cycles"
    found = describe(view)
    failures = []

    surface = found.get("CurvatureEdgeWeights1:0")
    if surface is None or not surface["visible"]:
        failures.append("the surface (Weighted Surface) is not visible")
    for key in ("genus3.off:0", "CurvatureFrame1:0"):
        if found.get(key) is not None and found[key]["visible"]:
            failures.append("%s is still shown under the weighted surface" % key)
    check_hidden(found, "CurvatureEdgeWeights1:1", failures)
    check_hidden(found, "FundamentalCycles1:1", failures)

    if step == "cycles":
        key, array, producer = "FundamentalCycles1:0", "CycleId", FindSource("FundamentalCycles1")
    else:
        key, array, producer = "CyclePairing1:0", "PairId", FindSource("CyclePairing1")
        inputs = {"Cycles": [], "Surface": []}
        for label, prop in (("Cycles", producer.SMProxy.GetProperty("Cycles")),
                            ("Surface", producer.SMProxy.GetProperty("Input"))):
            for i in range(prop.GetNumberOfProxies()):
                names = [n for (n, _), p in GetSources().items()
                         if p.SMProxy == prop.GetProxy(i)]
                inputs[label].append("%s:%d" % (names[0] if names else "?",
                                                prop.GetOutputPortForConnection(i)))
        found["CyclePairing1 inputs"] = inputs
        if inputs["Cycles"] != ["FundamentalCycles1:0"]:
            failures.append("the input dialog gave Cycles = %s, expected the selected "
                            "FundamentalCycles1:0" % inputs["Cycles"])
        if inputs["Surface"] != ["genus3.off:0"]:
            failures.append("Surface = %s, expected genus3.off:0" % inputs["Surface"])
    check_thick_and_coloured(found, key, array, failures)

    info = producer.GetDataInformation().DataInformation
    counts = check_colours_on_screen(view, producer, array, step, failures)

    # The view as the user sees it, legend included (compared with the baseline).
    save_view(view, os.path.join(WORK, "gui-%s.png" % step))

    report_and_grab(step, {"representations": found, "colour_pixels": counts,
                           "failures": failures, "cells": info.GetNumberOfCells()})


main()
