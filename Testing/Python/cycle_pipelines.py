"""The separate filters' pipelines that the Python tests compare the all-in-one filter and
the command line with (one place, so that every test builds them the same way):

- min_max_sets(frame_port): vtkCurvatureEdgeWeights Minimum and Maximum on a
  vtkCurvatureFrame output, each into a vtkFundamentalCycles (the paper's two sets, Sec. 5);
- merged(surface, sets): vtkCyclePairing merging the two sets (Sec. 4.2), updated;
- nearer_shortest(frame_port): vtkCurvatureEdgeWeights Nearer into vtkFundamentalCycles
  with the shortest basis (issue 12), updated.
"""
from curvaturecycles import vtkCurvatureEdgeWeights, vtkCyclePairing, vtkFundamentalCycles


def min_max_sets(frame_port):
    """The minimum and the maximum curvature set: two vtkFundamentalCycles, not updated."""
    sets = []
    for direction in ("Minimum", "Maximum"):
        weights = vtkCurvatureEdgeWeights()
        weights.SetInputConnection(frame_port)
        getattr(weights, "SetDirectionTo" + direction)()
        cycles = vtkFundamentalCycles()
        cycles.SetInputConnection(weights.GetOutputPort())
        sets.append(cycles)
    return sets


def merged(surface, sets):
    """The merge of the two sets by vtkCyclePairing on `surface` (an output port or a
    vtkPolyData), updated."""
    pairing = vtkCyclePairing()
    if hasattr(surface, "GetProducer"):
        pairing.SetInputConnection(0, surface)
    else:
        pairing.SetInputData(0, surface)
    pairing.SetCyclesConnection(sets[0].GetOutputPort(0))
    pairing.SetSecondCyclesConnection(sets[1].GetOutputPort(0))
    pairing.Update()
    return pairing


def nearer_shortest(frame_port):
    """The curvature-aware cycles: Nearer weights, the shortest basis; its vtkFundamentalCycles,
    updated."""
    weights = vtkCurvatureEdgeWeights()
    weights.SetInputConnection(frame_port)
    weights.SetDirectionToNearer()
    cycles = vtkFundamentalCycles()
    cycles.SetInputConnection(weights.GetOutputPort())
    cycles.SetBasisMethodToShortest()
    cycles.Update()
    return cycles
