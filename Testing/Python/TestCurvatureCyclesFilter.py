"""vtkCurvatureCycles from Python (issue 16): the wrapped all-in-one filter with its defaults
(the paper's min + max merge) gives the cycles of the separate filters' pipeline
(vtkCurvatureFrame -> vtkCurvatureEdgeWeights min / max -> vtkFundamentalCycles ->
vtkCyclePairing): the same cycle count, point ids and lengths, on genus3.off; 2g cycles, and
every cycle has its partner (PairedCycleId). The same for Nearer Angle + Shortest, and for
the frame's estimator and field smoothing choices (both sets of settings)."""
import os
import sys

from curvaturecycles import (vtkCurvatureCycles, vtkCurvatureEdgeWeights, vtkCurvatureFrame,
                             vtkCyclePairing, vtkFundamentalCycles, vtkOFFReader)

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAILED: " + what)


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
allsteps = vtkCurvatureCycles()
allsteps.SetInputConnection(reader.GetOutputPort())
allsteps.Update()

frame = vtkCurvatureFrame()
frame.SetInputConnection(reader.GetOutputPort())
sets = []
for direction in ("Minimum", "Maximum"):
    weights = vtkCurvatureEdgeWeights()
    weights.SetInputConnection(frame.GetOutputPort())
    getattr(weights, "SetDirectionTo" + direction)()
    cycles = vtkFundamentalCycles()
    cycles.SetInputConnection(weights.GetOutputPort())
    sets.append(cycles)
pairing = vtkCyclePairing()
pairing.SetInputConnection(0, reader.GetOutputPort())
pairing.SetCyclesConnection(sets[0].GetOutputPort(0))
pairing.SetSecondCyclesConnection(sets[1].GetOutputPort(0))
pairing.Update()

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
aware = vtkCurvatureCycles()
aware.SetInputConnection(reader.GetOutputPort())
aware.SetWeightingToNearerAngle()
aware.SetSecondSetToNone()
aware.PairOff()
aware.SetBasisMethodToShortest()
aware.Update()
nearer = vtkCurvatureEdgeWeights()
nearer.SetInputConnection(frame.GetOutputPort())
nearer.SetDirectionToNearer()
shortest = vtkFundamentalCycles()
shortest.SetInputConnection(nearer.GetOutputPort())
shortest.SetBasisMethodToShortest()
shortest.Update()
got, want = aware.GetOutput(), shortest.GetOutput()
check(got.GetNumberOfCells() == 6 and cycles_of(got) == cycles_of(want),
      "Nearer Angle + Shortest: the separate filters' cycles (%d vs %d cycles)" %
      (got.GetNumberOfCells(), want.GetNumberOfCells()))
check(got.GetFieldData().GetArray("BasisBound") is not None and
      got.GetFieldData().GetArray("BasisOptimal") is not None, "BasisOptimal and BasisBound")
merge_nearer = vtkCurvatureCycles()
merge_nearer.SetInputConnection(reader.GetOutputPort())
merge_nearer.SetWeightingToNearerAngle()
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


def separate(estimator, smoothing, alignment, nearer_shortest):
    """vtkCurvatureFrame with these settings -> weights -> cycles (-> pairing)."""
    f = vtkCurvatureFrame()
    f.SetInputConnection(reader.GetOutputPort())
    f.SetEstimator(estimator)
    f.SetFieldSmoothing(smoothing)
    f.SetFieldAlignment(alignment)
    if nearer_shortest:
        w = vtkCurvatureEdgeWeights()
        w.SetInputConnection(f.GetOutputPort())
        w.SetDirectionToNearer()
        c = vtkFundamentalCycles()
        c.SetInputConnection(w.GetOutputPort())
        c.SetBasisMethodToShortest()
        c.Update()
        return c.GetOutput()
    both = []
    for direction in ("Minimum", "Maximum"):
        w = vtkCurvatureEdgeWeights()
        w.SetInputConnection(f.GetOutputPort())
        getattr(w, "SetDirectionTo" + direction)()
        c = vtkFundamentalCycles()
        c.SetInputConnection(w.GetOutputPort())
        both.append(c)
    p = vtkCyclePairing()
    p.SetInputConnection(0, reader.GetOutputPort())
    p.SetCyclesConnection(both[0].GetOutputPort(0))
    p.SetSecondCyclesConnection(both[1].GetOutputPort(0))
    p.Update()
    return p.GetOutput()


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
    for nearer_shortest in (False, True):
        one = vtkCurvatureCycles()
        one.SetInputConnection(reader.GetOutputPort())
        one.SetEstimator(estimator)
        one.SetFieldSmoothing(smoothing)
        one.SetFieldAlignment(alignment)
        if nearer_shortest:
            one.SetWeightingToNearerAngle()
            one.SetSecondSetToNone()
            one.PairOff()
            one.SetBasisMethodToShortest()
        one.Update()
        got, want = one.GetOutput(), separate(estimator, smoothing, alignment, nearer_shortest)
        what = "Estimator %d, FieldSmoothing %d, FieldAlignment %g, %s" % (
            estimator, smoothing, alignment,
            "Nearer + Shortest" if nearer_shortest else "min + max merge")
        check(got.GetNumberOfCells() == 6 and cycles_of(got) == cycles_of(want),
              "%s: the separate filters' cycles (%d vs %d cycles)"
              % (what, got.GetNumberOfCells(), want.GetNumberOfCells()))
        check(close(frame_values(got), frame_values(want)),
              "%s: the separate frame's directions at the cycles' points" % what)
        if not nearer_shortest:
            # The settings reach the frame: its directions differ from the default frame's.
            check(not close(frame_values(got), defaults_frame), "%s: a frame other than the "
                  "default one (the setting is not ignored)" % what)
printed = str(allsteps)
for line in ("Estimator: CurvatureTensor", "FieldSmoothing: Laplacian", "FieldAlignment: 0.3"):
    check(line in printed, "PrintSelf prints '%s'" % line)

print("TestCurvatureCyclesFilter.py: %d failures" % len(failures))
sys.exit(1 if failures else 0)
