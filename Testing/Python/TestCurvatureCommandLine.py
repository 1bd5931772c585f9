# SPDX-License-Identifier: BSD-3-Clause
"""curvature-cycles --field laplacian|optimal, --field-alignment and the route / edge angle
of the report (issue 12).

On Testing/Data/torus.off and genus3.off: the JSON's route_angle and edge_angle equal an
independent re-computation from the written cycles (chords 4 edges on against the frame at
the middle vertex, nearer angle in the tangent plane, weighted by length x anisotropy
||k2|-|k1||/(|k1|+|k2|)), lie in [0, 45], and are absent when the run computes no frame;
--field optimal and --weights nearer (with and without --basis shortest) run and give their
2g cycles; --curvature (the combined selection of CombinedBasis.h) gives 2g cycles within 1.25x
the Euclidean shortest basis's length and reports its choice per component (JSON, text, field
data); bad values of the new flags are refused with exit status 1.
"""
import json
import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from checker import Checker  # noqa: E402
from cli_run import DATA, TMP, read_output, run  # noqa: E402

check = Checker("TestCurvatureCommandLine.py")  # the tests' one checker (checker.py)


def angles_from_file(path):
    """Route and edge angle of the cycles in path, from scratch."""
    out = read_output(vtkXMLPolyDataReader(), path)
    pd = out.GetPointData()
    x = vtk_to_numpy(out.GetPoints().GetData())
    mn = vtk_to_numpy(pd.GetArray("MinCurvatureDirection"))
    mx = vtk_to_numpy(pd.GetArray("MaxCurvatureDirection"))
    k1 = np.abs(vtk_to_numpy(pd.GetArray("MinCurvature")))
    k2 = np.abs(vtk_to_numpy(pd.GetArray("MaxCurvature")))
    orig = vtk_to_numpy(pd.GetArray("vtkOriginalPointIds"))
    aniso = np.where(k1 + k2 > 0, np.abs(k2 - k1) / np.maximum(k1 + k2, 1e-300), 0.0)

    def nearer(d, p):
        a, b = abs(np.dot(d, mn[p])), abs(np.dot(d, mx[p]))
        t = math.atan2(b, a)
        return min(t, math.pi / 2 - t)

    sums = {"route": [0.0, 0.0], "edge": [0.0, 0.0]}
    for c in range(out.GetNumberOfCells()):
        cell = out.GetCell(c)
        v = [cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())]
        if len(v) > 1 and orig[v[0]] == orig[v[-1]]:
            v = v[:-1]
        n = len(v)
        k = min(4, n // 2)
        for i in range(n):
            a, b = v[i], v[(i + 1) % n]
            for end in (a, b):
                w = 0.5 * np.linalg.norm(x[b] - x[a]) * aniso[end]
                sums["edge"][0] += w * nearer(x[b] - x[a], end)
                sums["edge"][1] += w
            a, b, m = v[i], v[(i + k) % n], v[(i + k // 2) % n]
            w = np.linalg.norm(x[b] - x[a]) * aniso[m]
            sums["route"][0] += w * nearer(x[b] - x[a], m)
            sums["route"][1] += w
    return tuple(math.degrees(s / w) for s, w in (sums["route"], sums["edge"]))


def main():
    for mesh, genus in (("torus.off", 1), ("genus3.off", 3)):
        for extra in ([], ["--field", "optimal"], ["--field", "optimal", "--field-alignment", "0.8"]):
            for sets in (["--weights", "min"], ["--merge"], ["--weights", "nearer"],
                         ["--weights", "nearer", "--basis", "shortest"]):
                out = os.path.join(TMP, "curvature-cli-%s.vtp" % mesh[:-4])
                code, stdout, stderr = run(os.path.join(DATA, mesh), *sets, *extra, "-o", out,
                                           "--json")
                what = "%s %s" % (mesh, " ".join(sets + extra))
                check(code == 0, "%s: exit 0 (%s)" % (what, stderr.strip()))
                if code != 0:
                    continue
                report = json.loads(stdout)
                check(len(report["cycles"]) == 2 * genus, "%s: 2g cycles" % what)
                check("route_angle" in report and "edge_angle" in report,
                      "%s: route and edge angle reported" % what)
                if "route_angle" not in report:
                    continue
                route, edge = angles_from_file(out)
                check(abs(report["route_angle"] - route) < 1e-6,
                      "%s: route angle %.6f = re-computed %.6f" % (what, report["route_angle"], route))
                check(abs(report["edge_angle"] - edge) < 1e-6,
                      "%s: edge angle %.6f = re-computed %.6f" % (what, report["edge_angle"], edge))
                check(0 <= route <= 45 and 0 <= edge <= 45, "%s: angles in [0, 45]" % what)
    code, stdout, _ = run(os.path.join(DATA, "torus.off"), "-o", os.path.join(TMP, "plain.vtp"),
                          "--json")
    check(code == 0 and "route_angle" not in json.loads(stdout), "no frame: no route angle")
    code, stdout, _ = run(os.path.join(DATA, "torus.off"), "--weights", "min", "-o",
                          os.path.join(TMP, "plain.vtp"))
    check(code == 0 and "alignment: route angle" in stdout, "text report: alignment line")
    for bad in (["--field", "smooth"], ["--field-alignment", "1.5"], ["--field-alignment", "x"]):
        code, _, stderr = run(os.path.join(DATA, "torus.off"), *bad)
        check(code == 1 and bad[0] in stderr, "%s refused (%s)" % (" ".join(bad), stderr.strip()))
    # --curvature (issue 12 items 3, 4): the greedy over the Euclidean and the nearer-metric
    # candidates (CombinedBasis.h). 2g cycles, its choice per component in the report and the
    # file, never longer than 1.25x the Euclidean shortest basis (same tolerance), and that
    # basis itself when the choice is "euclidean".
    for mesh, genus in (("torus.off", 1), ("genus3.off", 3)):
        out = os.path.join(TMP, "curvature-flag.vtp")
        code, stdout, stderr = run(os.path.join(DATA, mesh), "--curvature", "-o", out, "--json",
                                   "--force")
        check(code == 0, "%s --curvature: exit 0 (%s)" % (mesh, stderr.strip()))
        code2, stdout2, stderr2 = run(os.path.join(DATA, mesh), "--basis", "shortest", "--json")
        check(code2 == 0, "%s --basis shortest: exit 0 (%s)" % (mesh, stderr2.strip()))
        if code != 0 or code2 != 0:
            continue
        mine, euclid = json.loads(stdout), json.loads(stdout2)
        check(len(mine["cycles"]) == 2 * genus, "%s --curvature: 2g cycles" % mesh)
        check(mine.get("basis") == "combined" and mine.get("basis_bound") is None,
              "%s --curvature: basis combined, no certified bound claimed" % mesh)
        selection = mine.get("curvature_selection", [])
        check(len(selection) == 1 and selection[0] in ("combined", "nearer", "euclidean"),
              "%s --curvature: one selection per component (%s)" % (mesh, selection))
        total = sum(c["length"] for c in mine["cycles"])
        shortest = sum(c["length"] for c in euclid["cycles"])
        check(total <= 1.25 * shortest * (1 + 1e-9),
              "%s --curvature: length %.6f <= 1.25 x Euclidean shortest %.6f" % (mesh, total,
                                                                                 shortest))
        if selection == ["euclidean"]:
            check(sorted(c["edges"] for c in mine["cycles"]) ==
                  sorted(c["edges"] for c in euclid["cycles"]),
                  "%s --curvature fell back: the Euclidean shortest basis" % mesh)
        route, _ = angles_from_file(out)
        check(abs(mine["route_angle"] - route) < 1e-6,
              "%s --curvature: route angle = re-computed" % mesh)
        cycles = read_output(vtkXMLPolyDataReader(), out)
        sel = cycles.GetFieldData().GetArray("CurvatureSelection")
        pools = cycles.GetCellData().GetArray("CandidateMetric")
        check(sel is not None and sel.GetNumberOfTuples() == 1 and
              ("combined", "nearer", "euclidean")[int(sel.GetTuple1(0))] == selection[0],
              "%s: CurvatureSelection field data as reported" % mesh)
        check(pools is not None and pools.GetNumberOfTuples() == 2 * genus and
              all(pools.GetTuple1(i) in (0, 1, 2, 3) for i in range(2 * genus)),
              "%s: CandidateMetric 0-3 per cycle" % mesh)
        text_code, text, _ = run(os.path.join(DATA, mesh), "--curvature")
        check(text_code == 0 and "curvature selection per component: " + selection[0] in text,
              "%s --curvature: text report names the selection" % mesh)
    for bad in (["--curvature", "--merge"], ["--curvature", "--weights", "min"],
                ["--curvature", "--weights", "min", "--partners", "shortest"]):
        code, _, stderr = run(os.path.join(DATA, "torus.off"), *bad)
        check(code == 1 and "--curvature" in stderr,
              "%s refused (%s)" % (" ".join(bad), stderr.strip()))
    code, stdout, _ = run("--help")
    check("--field laplacian|optimal" in stdout and "--field-alignment" in stdout and
          "min|max|nearer" in stdout and "Euclidean and the nearer-metric" in stdout,
          "--help documents --field and --field-alignment")
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
