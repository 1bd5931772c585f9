# SPDX-License-Identifier: BSD-3-Clause
"""curvature-cycles --field optimal: the cross field's diagnostics in --json and --verbose
(issue 12).

On Testing/Data/torus.off, genus3.off, multi.vtp (three components) and bounded.ply (boundary
loops), at the default FieldAlignment and at 0 (the smoothest field):
- the JSON's "cross_field" has the solver, its iterations, residual (<= the tolerance when
  converged) and multigrid levels, and per component the mode, singular faces and index sums;
- the Poincare-Hopf sums are recomputed here from the input file alone: per component (by
  connectivity, numbered by lowest face) V - E + F and the boundary loops b, so that
  index_sum + boundary_index_sum = expected_index_sum = 4 (chi + b), and index_sum = 4 chi
  on closed components;
- the singular faces and the index sum equal those of vtkCurvatureFrame's SingularityIndex
  (the filter, an independent path from the CLI's chain) on the same file;
- the text report lists them with --verbose only; no "cross_field" without an optimal field.
Bad input: an icosphere (no anisotropy anywhere) is reported "isotropic", with a warning
that gives the count and the first component, and its points are all flat (SingularKind
bit 2), so its direction weights are all hubs.
"""
import json
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter
from vtkmodules.vtkFiltersSources import vtkPlatonicSolidSource
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

from curvaturecycles import vtkCurvatureEdgeWeights, vtkCurvatureFrame, vtkOFFReader

from checker import Checker  # noqa: E402
from cli_run import DATA, TMP, run  # noqa: E402

check = Checker("TestCrossFieldCommandLine.py")  # the tests' one checker (checker.py)


def read(path):
    reader = {".off": vtkOFFReader, ".vtp": vtkXMLPolyDataReader, ".ply": vtkPLYReader}[
        os.path.splitext(path)[1]]()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def faces_of(poly):
    faces = []
    cells = poly.GetPolys()
    ids = vtk_to_numpy(cells.GetConnectivityArray())
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    for f in range(len(offsets) - 1):
        faces.append([int(i) for i in ids[offsets[f]:offsets[f + 1]]])
    return faces


class Sets:
    def __init__(self):
        self.parent = {}

    def find(self, x):
        self.parent.setdefault(x, x)
        while self.parent[x] != x:
            self.parent[x] = self.parent[self.parent[x]]
            x = self.parent[x]
        return x

    def union(self, a, b):
        a, b = self.find(a), self.find(b)
        if a != b:
            self.parent[max(a, b)] = min(a, b)


def topology(faces):
    """Per component (ordered by lowest face): (chi, boundary loops), from scratch."""
    points = Sets()
    for f in faces:
        for v in f[1:]:
            points.union(f[0], v)
    order, comp_of_root = [], {}
    for f in faces:
        r = points.find(f[0])
        if r not in comp_of_root:
            comp_of_root[r] = len(order)
            order.append(r)
    n = len(order)
    verts, edges, nfaces = [set() for _ in range(n)], [dict() for _ in range(n)], [0] * n
    for f in faces:
        c = comp_of_root[points.find(f[0])]
        nfaces[c] += 1
        for i, a in enumerate(f):
            b = f[(i + 1) % len(f)]
            verts[c].add(a)
            key = (min(a, b), max(a, b))
            edges[c][key] = edges[c].get(key, 0) + 1
    result = []
    for c in range(n):
        loops = Sets()
        boundary = [e for e, k in edges[c].items() if k == 1]
        for a, b in boundary:
            loops.union(a, b)
        b = len({loops.find(a) for a, _ in boundary})
        result.append((len(verts[c]) - len(edges[c]) + nfaces[c], b))
    return result


def filter_indices(poly, alignment):
    frame = vtkCurvatureFrame()
    frame.SetInputData(poly)
    frame.SetFieldSmoothingToGloballyOptimal()
    frame.SetFieldAlignment(alignment)
    frame.Update()
    index = vtk_to_numpy(frame.GetOutput().GetCellData().GetArray("SingularityIndex"))
    return int(np.count_nonzero(index)), int(index.sum()), frame


def check_report(what, report, topo, filtered):
    field = report.get("cross_field")
    check(field is not None, "%s: cross_field reported" % what)
    if field is None:
        return
    check(field["solver"] == "multigrid" and field["multigrid_levels"] >= 1,
          "%s: multigrid solver with its levels (%s)" % (what, field["multigrid_levels"]))
    check(field["solver_iterations"] > 0 and field["solver_converged"],
          "%s: iterations > 0, converged" % what)
    comps = field["components"]
    check(len(comps) == len(topo), "%s: %d components (independent count %d)"
          % (what, len(comps), len(topo)))
    for c, ((chi, loops), k) in enumerate(zip(topo, comps)):
        check(k["expected_index_sum"] == 4 * (chi + loops),
              "%s component %d: expected %d = 4 (chi %d + loops %d)"
              % (what, c, k["expected_index_sum"], chi, loops))
        check(k["index_sum"] + k["boundary_index_sum"] == k["expected_index_sum"],
              "%s component %d: Poincare-Hopf" % (what, c))
        if loops == 0:
            check(k["index_sum"] == 4 * chi, "%s component %d: closed, 4 chi" % (what, c))
    singular, total = filtered
    check(field["singular_faces"] == singular == sum(k["singular_faces"] for k in comps),
          "%s: singular faces %d = the filter's %d" % (what, field["singular_faces"], singular))
    check(sum(k["index_sum"] for k in comps) == total,
          "%s: index sum = the filter's %d" % (what, total))


def icosphere(path):
    solid = vtkPlatonicSolidSource()
    solid.SetSolidTypeToIcosahedron()
    tri = vtkTriangleFilter()
    tri.SetInputConnection(solid.GetOutputPort())
    sub = vtkLoopSubdivisionFilter()
    sub.SetInputConnection(tri.GetOutputPort())
    sub.SetNumberOfSubdivisions(4)
    sub.Update()
    poly = sub.GetOutput()
    pts = poly.GetPoints()
    for i in range(pts.GetNumberOfPoints()):
        x = np.array(pts.GetPoint(i))
        pts.SetPoint(i, *(x / np.linalg.norm(x)))
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(poly)
    writer.Write()


def main():
    out = os.path.join(TMP, "cross-field-cli.vtp")
    for mesh in ("torus.off", "genus3.off", "multi.vtp", "bounded.ply"):
        path = os.path.join(DATA, mesh)
        poly = read(path)
        topo = topology(faces_of(poly))
        for alignment in ("0.3", "0"):
            what = "%s --field-alignment %s" % (mesh, alignment)
            code, stdout, stderr = run(path, "--field", "optimal", "--field-alignment",
                                       alignment, "--weights", "min", "--json", "-o", out,
                                       "--force")
            check(code == 0, "%s: exit 0 (%s)" % (what, stderr.strip()))
            if code != 0:
                continue
            report = json.loads(stdout)
            singular, total, _ = filter_indices(poly, float(alignment))
            check_report(what, report, topo, (singular, total))
            modes = {k["mode"] for k in report["cross_field"]["components"]}
            wanted = {"aligned"} if alignment != "0" else {"smoothest"}
            check(modes == wanted, "%s: modes %s" % (what, modes))
            if alignment == "0":
                check(all(k["power_iterations"] >= 1 and k["converged"]
                          for k in report["cross_field"]["components"]),
                      "%s: inverse power iterations ran and converged" % what)
        code, stdout, _ = run(path, "--field", "optimal", "--weights", "min", "--verbose", "-o",
                              out, "--force")
        report = json.loads(run(path, "--field", "optimal", "--weights", "min", "--json", "-o",
                                out, "--force")[1])
        check(code == 0 and "cross field: multigrid solver" in stdout,
              "%s --verbose: cross field line" % mesh)
        for c, k in enumerate(report["cross_field"]["components"]):
            line = "  component %d: aligned, %d singular faces, index sum %d + boundary %d" % (
                c, k["singular_faces"], k["index_sum"], k["boundary_index_sum"])
            check(line in stdout, "%s --verbose: '%s'" % (mesh, line))
        code, stdout, _ = run(path, "--field", "optimal", "--weights", "min", "-o", out, "--force")
        check(code == 0 and "cross field:" not in stdout, "%s: no cross field line without "
              "--verbose" % mesh)
    for flags in (["--weights", "min"], ["--weights", "length"], ["--field", "laplacian",
                                                                  "--weights", "max"]):
        code, stdout, _ = run(os.path.join(DATA, "torus.off"), *flags, "--json", "-o", out,
                              "--force")
        check(code == 0 and "cross_field" not in json.loads(stdout),
              "%s: no cross_field without --field optimal" % " ".join(flags))
    # Bad input: no anisotropy anywhere.
    sphere = os.path.join(TMP, "cross-field-icosphere.vtp")
    icosphere(sphere)
    code, stdout, stderr = run(sphere, "--field", "optimal", "--weights", "min", "--json", "-o",
                               out, "--force")
    check(code == 0, "icosphere: exit 0 (%s)" % stderr.strip())
    if code == 0:
        report = json.loads(stdout)
        comps = report["cross_field"]["components"]
        check(len(comps) == 1 and comps[0]["mode"] == "isotropic" and
              comps[0]["index_sum"] == 8, "icosphere: isotropic, index sum 8 (%s)" % comps)
        warned = [p for p in report["problems"]
                  if "1 components without anisotropy (first: component 0)" in p]
        check(len(warned) == 1 and "hubs" in warned[0],
              "icosphere: one warning with the count and first id (%s)" % report["problems"])
        check(warned and warned[0] in stderr, "icosphere: the warning on stderr")
    _, _, frame = filter_indices(read(sphere), 0.3)
    kinds = vtk_to_numpy(frame.GetOutput().GetPointData().GetArray("SingularKind"))
    check(bool(np.all(kinds & 2)), "icosphere: every point flat (SingularKind bit 2)")
    weights = vtkCurvatureEdgeWeights()
    weights.SetInputConnection(frame.GetOutputPort())
    weights.Update()
    w = weights.GetOutput().GetCellData().GetArray("EdgeWeights")
    values = vtk_to_numpy(w) if w is not None else None
    check(values is not None and np.all(values == weights.GetHubWeight()),
          "icosphere: every direction weight is the hub weight")
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
