"""Asserts what TestGuiRecipe.sh's run of the ParaView GUI left in its folder, against the
command line on the same mesh:

- paraview played GuiRecipe.xml to its end (exit status 0, "Success =  true"): the menu entry
  and the three combo boxes of the recipe exist;
- GuiRecipeCheck.py ran in the GUI and found nothing wrong (gui-checks.json, step "recipe":
  the recipe's properties, the surface kept, the cycles as 4-pixel tubes coloured by PairId,
  the decomposition hidden, two pair colours on screen);
- the all-in-one filter's stage options in the GUI (its proxy's values, which the panel
  shows) are the core's defaults (ALL_IN_ONE_STAGE_OPTIONS of TestServerManagerXML.py); their
  showing and hiding in the panel is checked by GuiRecipe.xml's pqcheck events;
- the GUI's cycles are the command line's `curvature-cycles MESH --curvature --json`
  (cli.json): the same number of cycles, 2g of the mesh's genus, the same total length to
  1e-9 relative, and the same lengths and edge counts cycle by cycle (sorted; the JSON
  prints 10 significant digits);
- the log has no "Could not create pixmap" line.

    /usr/bin/python3 CheckGuiRecipe.py <work folder> <paraview exit status>
"""

import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
# The core's defaults as the XML check reads them (plain Python).
from TestServerManagerXML import ALL_IN_ONE_STAGE_OPTIONS, core_defaults  # noqa: E402

RELATIVE = 1e-9


def check_stage_options(step, failures):
    """The stage options in the GUI's proxy (what its panel shows) are the core's defaults."""
    structs = core_defaults(os.path.join(HERE, "..", ".."))
    shown = step.get("stage_options", {})
    for name, (_, field) in sorted(ALL_IN_ONE_STAGE_OPTIONS.items()):
        struct, member = field.split("::")
        want = structs.get(struct, {}).get(member)
        got = shown.get(name)
        if got is None or want is None or abs(got - want) > 1e-12 * max(1.0, abs(want)):
            failures.append("the GUI shows %s = %s, the core default (%s) is %s"
                            % (name, got, field, want))
    print("stage options in the GUI: %s" % shown)


def main(work, status):
    failures = []
    log = open(os.path.join(work, "paraview.log"), errors="replace").read()
    if status != 0 or "Success =  true" not in log:
        failures.append("paraview did not play GuiRecipe.xml to its end (exit status %d; see "
                        "the log above for the event that failed)" % status)
    pixmaps = [line for line in log.splitlines() if "Could not create pixmap" in line]
    if pixmaps:
        failures.append("%d 'Could not create pixmap' lines, first: %s"
                        % (len(pixmaps), pixmaps[0]))

    cli = json.load(open(os.path.join(work, "cli.json")))
    want = sorted((c["length"], c["edges"]) for c in cli["cycles"])
    genus = sum(c["genus"] for c in cli["components"])
    if len(want) != 2 * genus or genus == 0:
        failures.append("the command line gave %d cycles on a surface of genus %d"
                        % (len(want), genus))

    report_path = os.path.join(work, "gui-checks.json")
    report = json.load(open(report_path)) if os.path.exists(report_path) else {}
    step = report.get("recipe")
    if step is None:
        failures.append("GuiRecipeCheck.py did not run (or failed) in the GUI")
    else:
        failures += ["recipe: %s" % f for f in step["failures"]]
        check_stage_options(step, failures)
        got = sorted((c["length"], c["edges"]) for c in step.get("cycles", []))
        total_got, total_want = sum(l for l, _ in got), sum(l for l, _ in want)
        print("GUI: %d cycles, total length %.12g; command line --curvature: %d cycles, total "
              "length %.12g" % (len(got), total_got, len(want), total_want))
        print("colour pixels per PairId: %s" % step.get("colour_pixels"))
        if len(got) != len(want):
            failures.append("the GUI made %d cycles, the command line %d" % (len(got), len(want)))
        elif abs(total_got - total_want) > RELATIVE * abs(total_want):
            failures.append("total length %.12g in the GUI, %.12g from the command line "
                            "(relative %.3g)" % (total_got, total_want,
                                                 abs(total_got - total_want) / total_want))
        else:
            for (lg, eg), (lw, ew) in zip(got, want):
                if eg != ew or abs(lg - lw) > RELATIVE * max(abs(lw), 1e-300):
                    failures.append("a cycle of length %.12g with %d edges in the GUI, %.12g "
                                    "with %d edges from the command line" % (lg, eg, lw, ew))
    for failure in failures:
        print("FAIL " + failure)
    if failures:
        sys.exit(1)
    print("ok: the recipe in the GUI gives the command line's --curvature cycles, shown as "
          "tubes coloured by PairId on the surface")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
