"""Run inside the ParaView GUI's Python shell by GuiRecipe.xml, after the curvature-aware
recipe of Plugin/README.md (Open genus3.off; Curvature Cycles (all steps) with Weighting
Nearer Angle, Second Set None, Basis Method Combined; Apply). Checks, on the GUI's own
proxies, representations and view:

- the playback set the recipe's properties (else the combo boxes were not found or not set);
- (recorded, compared by CheckGuiRecipe.py) the values of the stage options the panel shows;
- the surface (the reader's output) is still visible; Decomposition (one line per mesh edge)
  has no representation;
- the cycles are shown with CurvatureCyclesRepresentation, as 4-pixel lines drawn as tubes,
  coloured by the cell array PairId (the recipe keeps Pair on: the single set is paired);
- at least two pair colours are on screen (GuiChecks.colour_counts).

It records the cycles the GUI computed (count, Length and EdgeCount of each cycle), saves the
view (gui-recipe.png, compared with Testing/Data/Baseline/gui-recipe.png) and writes all of it
to gui-checks.json, step "recipe"; CheckGuiRecipe.py compares the cycles with the command
line's `curvature-cycles genus3.off --curvature --json`.
"""

import os
import sys

from paraview import servermanager
from paraview.simple import FindSource, GetActiveView

# The shared checks (GuiChecks.py), copied next to this script by the test.
sys.path.insert(0, os.environ["CURVATURECYCLES_GUI_WORK"])
from GuiChecks import WORK, check_colours_on_screen, check_hidden  # noqa: E402
from GuiChecks import check_thick_and_coloured, describe, report_and_grab, save_view  # noqa: E402

RECIPE = {"Weighting": "Nearer Angle", "SecondSet": "None", "BasisMethod": "Combined"}
# The stage options of the all-in-one filter that the recipe leaves at their defaults; their
# values in the GUI's proxy (what the panel shows) are recorded for CheckGuiRecipe.py, which
# compares them with the core's defaults (TestServerManagerXML.ALL_IN_ONE_STAGE_OPTIONS).
STAGE_OPTIONS = ["Estimator", "AreaWeighted", "NeighborhoodRings", "FieldSmoothing",
                 "FieldAlignment", "SmoothingIterations", "TurbulenceThreshold", "AngleWeight",
                 "MaxLengthRatio", "RootsPerCycle"]
# The GUI names a source after its label, "Curvature Cycles (all steps)", without the
# characters a Python name cannot have.
SOURCE = "CurvatureCyclesallsteps1"


def main():
    view = GetActiveView()
    found = describe(view)
    failures = []
    producer = FindSource(SOURCE)
    if producer is None:
        failures.append("no %s in the pipeline" % SOURCE)
        report_and_grab("recipe", {"representations": found, "failures": failures})
        return
    settings = {name: producer.GetProperty(name).GetData() for name in RECIPE}
    stage_options = {}
    for name in STAGE_OPTIONS:
        prop = producer.SMProxy.GetProperty(name)
        stage_options[name] = float(prop.GetElement(0)) if prop is not None else None
    if settings != RECIPE:
        failures.append("the recipe's properties are %s, expected %s" % (settings, RECIPE))

    surface = found.get("genus3.off:0")
    if surface is None or not surface["visible"]:
        failures.append("the surface (genus3.off) is not visible")
    check_hidden(found, SOURCE + ":1", failures)
    key = SOURCE + ":0"
    check_thick_and_coloured(found, key, "PairId", failures)
    rep = found.get(key)
    if rep is not None and (rep["representation"] != "CurvatureCyclesRepresentation"
                            or rep["line_width"] != 4.0 or not rep["tubes"]):
        failures.append("%s is a %s, %g pixels wide, tubes %d; expected the "
                        "CurvatureCyclesRepresentation, 4 pixels, tubes 1"
                        % (key, rep["representation"], rep["line_width"], rep["tubes"]))
    counts = check_colours_on_screen(view, producer, "PairId", "recipe", failures)

    cycles = servermanager.Fetch(producer, idx=0)
    recorded = []
    if cycles is not None:
        length = cycles.GetCellData().GetArray("Length")
        edges = cycles.GetCellData().GetArray("EdgeCount")
        for c in range(cycles.GetNumberOfCells()):
            recorded.append({"length": length.GetValue(c) if length else None,
                             "edges": int(edges.GetValue(c)) if edges else None})

    # The view as the user sees it, legend included (compared with the baseline).
    save_view(view, os.path.join(WORK, "gui-recipe.png"))
    report_and_grab("recipe", {"representations": found, "colour_pixels": counts,
                               "settings": settings, "stage_options": stage_options,
                               "cycles": recorded, "failures": failures})


main()
