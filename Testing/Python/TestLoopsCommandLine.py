"""curvature-cycles with the loop flags of issue 13 on the bundled meshes: --loops
handle-tunnel writes g handle and g tunnel loops (LoopType, and "loop_type" in the JSON);
--remove-handles SIZE writes the repaired surface to --repaired FILE (GenusBefore,
GenusAfter, RemovedLoops) and computes the cycles on it; --cut FILE writes one disk per
component; bad values are refused with exit status 1."""
import json
import os
import sys

from checker import Checker
from cli_run import DATA, TMP, run
from surface_topology import topology

from curvaturecycles import vtkOFFReader, vtkSurfacePLYReader

from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter



def read(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def field(pd, name):
    return pd.GetFieldData().GetArray(name).GetValue(0)


def main():
    check = Checker("TestLoopsCommandLine")
    genus3 = os.path.join(DATA, "genus3.off")
    cycles = os.path.join(TMP, "loops-cli-cycles.vtp")

    code, out, err = run(genus3, "--loops", "handle-tunnel", "--json", "-o", cycles)
    report = json.loads(out) if code == 0 else {}
    types = [c.get("loop_type") for c in report.get("cycles", [])]
    check(code == 0 and types.count("handle") == 3 and types.count("tunnel") == 3,
          "--loops handle-tunnel on genus3.off: %s %s" % (types, err))
    written = read(cycles)
    check(written.GetCellData().GetArray("LoopType") is not None
          and written.GetNumberOfCells() == 6,
          "--loops handle-tunnel: the file holds 6 loops with LoopType")

    repaired = os.path.join(TMP, "loops-cli-repaired.vtp")
    code, out, err = run(os.path.join(DATA, "torus.off"), "--remove-handles", "100",
                         "--remove-kinds", "handles", "--repaired", repaired, "-o", cycles)
    check(code == 0 and "removed 1 loops" in out and "genus 1 -> 0" in out,
          "--remove-handles on torus.off: %s %s" % (out, err))
    pd = read(repaired)
    check((field(pd, "GenusBefore"), field(pd, "GenusAfter"), field(pd, "RemovedLoops")) == (1, 0, 1),
          "--repaired: field data GenusBefore 1, GenusAfter 0, RemovedLoops 1")
    check(topology(pd) == (2, 0),
          "--repaired: a closed sphere, got %s" % (topology(pd),))
    check(read(cycles).GetNumberOfCells() == 0,
          "after --remove-handles the cycles are those of the sphere (none)")

    disk = os.path.join(TMP, "loops-cli-disk.vtp")
    code, out, err = run(genus3, "--cut", disk, "-o", cycles)
    check(code == 0 and "cut to disks" in out and topology(read(disk))[0] == 1,
          "--cut on genus3.off: %s %s" % (out, err))

    # A bounded surface: no loop is labelled or cut, stderr says why (no label guessed), and
    # the component counts as refused: exit status 3 (README, bad-input table). Cutting a
    # bounded surface to a disk is well defined: exit 0 and one disk.
    bounded = os.path.join(DATA, "bounded.ply")
    code, out, err = run(bounded, "--loops", "handle-tunnel", "-o", cycles)
    check(code == 3 and "0 cycles" in out and "closed surfaces only" in err,
          "--loops handle-tunnel on bounded.ply: exit 3, 0 loops, why: %d %s %s" % (code, out, err))
    code, out, err = run(bounded, "--remove-handles", "5", "--repaired", repaired, "-o", cycles)
    check(code == 3 and "removed 0 loops" in out and "left alone" in err,
          "--remove-handles on bounded.ply: exit 3, nothing cut: %d %s %s" % (code, out, err))
    code, out, err = run(bounded, "--cut", disk, "-o", cycles)
    got = topology(read(disk)) if code == 0 else ()
    check(code == 0 and got == (1, 1),
          "--cut on bounded.ply: exit 0 and one disk (Euler 1, one boundary loop), got %d %s %s"
          % (code, got, err))
    # With --loops the cut has no loops to follow (refused): it is still made, and the report
    # says how, not "along 0 loops".
    code, out, err = run(bounded, "--loops", "handle-tunnel", "--cut", disk, "-o", cycles)
    got = topology(read(disk)) if os.path.exists(disk) else ()
    check(code == 3 and got == (1, 1) and "0 loops" not in out and "dual spanning tree" in out,
          "--loops handle-tunnel --cut on bounded.ply: exit 3, one disk, the report says how: "
          "%d %s %s" % (code, got, out))

    # A closed torus and a bounded surface in one file: the torus gets its handle and its
    # tunnel loop, the bounded component is refused by name, exit status 3.
    append = vtkAppendPolyData()
    for name in ("torus.off", "bounded.ply"):
        reader = vtkOFFReader() if name.endswith(".off") else vtkSurfacePLYReader()
        reader.SetFileName(os.path.join(DATA, name))
        reader.Update()
        # Side by side, far apart: the push-offs of one never meet the other.
        bounds = reader.GetOutput().GetBounds()
        shift = vtkTransform()
        shift.Translate(0.0 if name.endswith(".off") else 3.0 * (bounds[1] - bounds[0]), 0.0, 0.0)
        moved = vtkTransformPolyDataFilter()
        moved.SetTransform(shift)
        moved.SetInputData(reader.GetOutput())
        moved.Update()
        append.AddInputData(moved.GetOutput())
    append.Update()
    mixed = os.path.join(TMP, "loops-cli-closed-and-bounded.vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(mixed)
    writer.SetInputData(append.GetOutput())
    writer.Write()
    code, out, err = run(mixed, "--loops", "handle-tunnel", "--json", "-o", cycles)
    report = json.loads(out) if out.strip().startswith("{") else {}
    types = sorted(str(c.get("loop_type")) for c in report.get("cycles", []))
    check(code == 3 and types == ["handle", "tunnel"] and "component 1 has 2 boundary loops" in err,
          "--loops on a closed and a bounded component: exit 3, the torus labelled: %d %s %s"
          % (code, types, err))
    code, out, err = run(mixed, "--cut", disk, "-o", cycles)
    check(code == 0 and "cut to disks" in out,
          "--cut on a closed and a bounded component: exit 0, got %d %s" % (code, err))

    for bad in (["--remove-handles", "-1"], ["--remove-handles", "x"], ["--loops", "foo"],
                ["--remove-kinds", "all"]):
        code, out, err = run(genus3, *bad)
        check(code == 1 and "error" in err,
              "%s: expected exit status 1 and an error, got %d %s" % (bad, code, err))

    return check.result()


if __name__ == "__main__":
    sys.exit(main())
