"""vtkCurvatureCycles from Python (issue 16): the wrapped all-in-one filter with its defaults
(the paper's min + max merge) gives the cycles of the separate filters' pipeline
(vtkCurvatureFrame -> vtkCurvatureEdgeWeights min / max -> vtkFundamentalCycles ->
vtkCyclePairing): the same cycle count, point ids and lengths, on genus3.off; 2g cycles, and
every cycle has its partner (PairedCycleId). The same for Nearer Angle + Shortest, and for
the frame's estimator and field smoothing choices (both sets of settings)."""
import json
import os
import subprocess
import sys

from checker import Checker
from curvaturecycles import vtkCurvatureCycles, vtkCurvatureFrame, vtkOFFReader
from cycle_pipelines import merged, min_max_sets, nearer_shortest

check = Checker("TestCurvatureCyclesFilter.py")


def cycles_of(polydata):
    """Each cycle as (its vtkOriginalPointIds, its Length)."""
    ids = polydata.GetPointData().GetArray("vtkOriginalPointIds")
    length = polydata.GetCellData().GetArray("Length")
    out = []
    for c in range(polydata.GetNumberOfCells()):
        cell = polydata.GetCell(c).GetPointIds()
        out.append(([int(ids.GetValue(cell.GetId(k))) for k in range(cell.GetNumberOfIds())],
                    length.GetValue(c)))
    return out


reader = vtkOFFReader()
reader.SetFileName(os.path.join(os.environ["CURVATURECYCLES_DATA"], "genus3.off"))

# The curvature-aware settings: Nearer Angle weights, no second set, no pairing, the
# shortest basis.
NEARER_SHORTEST = ("SetWeightingToNearerAngle", "SetSecondSetToNone", "PairOff",
                   "SetBasisMethodToShortest")


def all_in_one(calls=(), **values):
    """vtkCurvatureCycles on the reader's surface, with each of calls made (no argument) and
    Set<name>(value) for each of values; not yet updated."""
    f = vtkCurvatureCycles()
    f.SetInputConnection(reader.GetOutputPort())
    for name, value in values.items():
        getattr(f, "Set" + name)(value)
    for call in calls:
        getattr(f, call)()
    return f


allsteps = all_in_one()
allsteps.Update()

frame = vtkCurvatureFrame()
frame.SetInputConnection(reader.GetOutputPort())
pairing = merged(reader.GetOutputPort(), min_max_sets(frame.GetOutputPort()))

mine, theirs = allsteps.GetOutput(0), pairing.GetOutput()
check(mine.GetNumberOfCells() == 6, "genus 3: 6 cycles (%d)" % mine.GetNumberOfCells())
check(cycles_of(mine) == cycles_of(theirs),
      "the all-in-one cycles (point ids, lengths) are the pipeline's")
partner = mine.GetCellData().GetArray("PairedCycleId")
check(partner is not None and
      sorted(int(partner.GetValue(c)) for c in range(mine.GetNumberOfCells())) == list(range(6)),
      "every cycle has a partner")
check(allsteps.GetWeighting() == vtkCurvatureCycles.MINIMUM_CURVATURE and
      allsteps.GetSecondSet() == vtkCurvatureCycles.OTHER_FIELD,
      "defaults: minimum curvature merged with the other field")

# The curvature-aware cycles in one filter (issue 12): Nearer Angle weights, the shortest
# basis, no second set: the cycles of vtkCurvatureFrame -> vtkCurvatureEdgeWeights Nearer ->
# vtkFundamentalCycles Shortest (same point ids and lengths), with BasisOptimal/BasisBound.
check(allsteps.GetBasisMethod() == vtkCurvatureCycles.TREE_COTREE and
      abs(allsteps.GetShortestBasisTolerance() - 0.05) < 1e-12,
      "defaults: the paper's tree-cotree basis, tolerance 0.05")
aware = all_in_one(NEARER_SHORTEST)
aware.Update()
got, want = aware.GetOutput(), nearer_shortest(frame.GetOutputPort()).GetOutput()
check(got.GetNumberOfCells() == 6 and cycles_of(got) == cycles_of(want),
      "Nearer Angle + Shortest: the separate filters' cycles (%d vs %d cycles)" %
      (got.GetNumberOfCells(), want.GetNumberOfCells()))
check(got.GetFieldData().GetArray("BasisBound") is not None and
      got.GetFieldData().GetArray("BasisOptimal") is not None, "BasisOptimal and BasisBound")
merge_nearer = all_in_one(("SetWeightingToNearerAngle",))
merge_nearer.GetExecutive().Update()
check(merge_nearer.GetOutput().GetNumberOfCells() == 0,
      "Nearer Angle with Second Set Other Field is refused (no output)")

# The frame's choices (issues 12, 16): the estimator and the field smoothing of
# vtkCurvatureFrame reach the all-in-one filter's frame. For each setting, the merged min + max
# basis and the curvature-aware Nearer + Shortest basis equal those of the separate filters
# with the same frame settings: the same cycles (point ids, lengths) and the same frame values
# at the cycles' points (the cycles carry the framed input's point data).
def frame_values(polydata):
    pd = polydata.GetPointData()
    return [[pd.GetArray(name).GetComponent(p, k)
             for name in ("MinCurvatureDirection", "MaxCurvatureDirection")
             for k in range(3)] for p in range(polydata.GetNumberOfPoints())]


def close(a, b):
    return len(a) == len(b) and all(
        len(x) == len(y) and all(abs(u - v) <= 1e-12 for u, v in zip(x, y)) for x, y in zip(a, b))


def separate(estimator, smoothing, alignment, aware_basis):
    """vtkCurvatureFrame with these settings -> weights -> cycles (-> pairing)."""
    f = vtkCurvatureFrame()
    f.SetInputConnection(reader.GetOutputPort())
    f.SetEstimator(estimator)
    f.SetFieldSmoothing(smoothing)
    f.SetFieldAlignment(alignment)
    if aware_basis:
        return nearer_shortest(f.GetOutputPort()).GetOutput()
    return merged(reader.GetOutputPort(), min_max_sets(f.GetOutputPort())).GetOutput()


check(allsteps.GetEstimator() == vtkCurvatureFrame().GetEstimator() and
      allsteps.GetFieldSmoothing() == vtkCurvatureFrame().GetFieldSmoothing() and
      allsteps.GetFieldAlignment() == vtkCurvatureFrame().GetFieldAlignment() and
      allsteps.GetEstimator() == vtkCurvatureCycles.CURVATURE_TENSOR and
      allsteps.GetFieldSmoothing() == vtkCurvatureCycles.LAPLACIAN,
      "defaults: the frame's (curvature tensor, Laplacian, alignment %g)"
      % allsteps.GetFieldAlignment())
defaults_frame = frame_values(mine)
for estimator, smoothing, alignment in (
        (vtkCurvatureCycles.NORMAL_COVARIANCE, vtkCurvatureCycles.LAPLACIAN, 0.3),
        (vtkCurvatureCycles.CURVATURE_TENSOR, vtkCurvatureCycles.GLOBALLY_OPTIMAL, 0.3),
        (vtkCurvatureCycles.NORMAL_COVARIANCE, vtkCurvatureCycles.GLOBALLY_OPTIMAL, 0.7)):
    for aware_basis in (False, True):
        one = all_in_one(NEARER_SHORTEST if aware_basis else (), Estimator=estimator,
                         FieldSmoothing=smoothing, FieldAlignment=alignment)
        one.Update()
        got, want = one.GetOutput(), separate(estimator, smoothing, alignment, aware_basis)
        what = "Estimator %d, FieldSmoothing %d, FieldAlignment %g, %s" % (
            estimator, smoothing, alignment,
            "Nearer + Shortest" if aware_basis else "min + max merge")
        check(got.GetNumberOfCells() == 6 and cycles_of(got) == cycles_of(want),
              "%s: the separate filters' cycles (%d vs %d cycles)"
              % (what, got.GetNumberOfCells(), want.GetNumberOfCells()))
        check(close(frame_values(got), frame_values(want)),
              "%s: the separate frame's directions at the cycles' points" % what)
        if not aware_basis:
            # The settings reach the frame: its directions differ from the default frame's.
            check(not close(frame_values(got), defaults_frame), "%s: a frame other than the "
                  "default one (the setting is not ignored)" % what)
# Basis Method COMBINED: what the command line's --curvature runs (the combined selection),
# the same cycles as `curvature-cycles genus3.off --curvature --json` (count, each cycle's
# length and edge count, sorted); refused without Nearer Angle and no second set.
combined = all_in_one(("SetWeightingToNearerAngle", "SetSecondSetToNone",
                       "SetBasisMethodToCombined"))
combined.Update()
cli = json.loads(subprocess.run(
    [os.environ["CURVATURECYCLES_CLI"], os.path.join(os.environ["CURVATURECYCLES_DATA"],
                                                     "genus3.off"), "--curvature", "--json",
     "-o", os.path.join(os.environ.get("CURVATURECYCLES_TMP", "."), "combined-cycles.vtp")],
    capture_output=True, text=True, check=True).stdout)
out = combined.GetOutput()
mine_combined = sorted((out.GetCellData().GetArray("Length").GetValue(c),
                        int(out.GetCellData().GetArray("EdgeCount").GetValue(c)))
                       for c in range(out.GetNumberOfCells()))
theirs_combined = sorted((c["length"], c["edges"]) for c in cli["cycles"])
check(len(mine_combined) == 6 and len(mine_combined) == len(theirs_combined) and all(
      e1 == e2 and abs(l1 - l2) <= 1e-9 * l2
      for (l1, e1), (l2, e2) in zip(mine_combined, theirs_combined)),
      "Basis Method Combined: the command line's --curvature cycles (%s vs %s)"
      % (mine_combined, theirs_combined))
check(out.GetFieldData().GetAbstractArray("CurvatureSelection") is not None,
      "Basis Method Combined: field data CurvatureSelection")
refused = all_in_one(("SetBasisMethodToCombined",))
refused.GetExecutive().Update()
check(refused.GetOutput().GetNumberOfCells() == 0,
      "Basis Method Combined with the min + max merge is refused (no output)")

printed = str(allsteps)
for line in ("Estimator: CurvatureTensor", "FieldSmoothing: Laplacian", "FieldAlignment: 0.3"):
    check(line in printed, "PrintSelf prints '%s'" % line)

sys.exit(check.result())
