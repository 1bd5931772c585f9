#!/usr/bin/env python3
"""Curvature-aware fundamental cycles from Python: the whole pipeline of the paper.

surface -> principal directions (Sec. 5) -> edge weights along the minimum and along the
maximum direction -> one cycle set per weighting (Sec. 3) -> merge of the two sets into one
basis of complementary pairs, each pair one min cycle and one max cycle (Sec. 4.2).

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \
        Examples/Python/curvature_pipeline.py Testing/Data/genus3.off cycles.vtp
"""
import sys

from curvaturecycles import (vtkCurvatureEdgeWeights, vtkCurvatureFrame, vtkCyclePairing,
                             vtkFundamentalCycles, vtkOFFReader)
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

source, target = sys.argv[1], sys.argv[2]

reader = vtkOFFReader()
reader.SetFileName(source)

# Point data MinCurvatureDirection, MaxCurvatureDirection, Normals, Singular, ...
frame = vtkCurvatureFrame()
frame.SetInputConnection(reader.GetOutputPort())
frame.SetEstimatorToCurvatureTensor()  # or SetEstimatorToNormalCovariance() (the paper's)
frame.SetSmoothingIterations(3)        # Laplacian smoothing of the line field (Sec. 5)


def cycles_along(direction):
    """Cycles of the minimum spanning tree on the angle to one principal direction."""
    weights = vtkCurvatureEdgeWeights()  # cell array EdgeWeights, read by the cycles filter
    weights.SetInputConnection(frame.GetOutputPort())
    weights.SetDirection(direction)
    cycles = vtkFundamentalCycles()
    cycles.SetInputConnection(weights.GetOutputPort())
    return cycles


along_min = cycles_along(vtkCurvatureEdgeWeights.MINIMUM)
along_max = cycles_along(vtkCurvatureEdgeWeights.MAXIMUM)

merge = vtkCyclePairing()
merge.SetInputConnection(0, frame.GetOutputPort())        # the surface
merge.SetCyclesConnection(along_min.GetOutputPort(0))     # set 0
merge.SetSecondCyclesConnection(along_max.GetOutputPort(0))  # set 1
merge.Update()

out = merge.GetOutput()
fields = out.GetFieldData()
if fields.GetArray("Merged").GetTuple1(0):
    print("merged the min and max sets into one basis")
else:  # no mixed basis exists (paper Sec. 4.2): the output is one whole set
    print("not merged:", fields.GetAbstractArray("MergeReason").GetValue(0))
source_set = out.GetCellData().GetArray("SourceSet")
pair = out.GetCellData().GetArray("PairId")
length = out.GetCellData().GetArray("Length")
for i in range(out.GetNumberOfCells()):
    print("cycle %d: from the %s set, pair %d, %d edges, length %.4f"
          % (i, "min" if source_set.GetTuple1(i) == 0 else "max", pair.GetTuple1(i),
             out.GetCell(i).GetNumberOfPoints() - 1, length.GetTuple1(i)))

writer = vtkXMLPolyDataWriter()
writer.SetInputData(out)
writer.SetFileName(target)
writer.Write()

# The example's own check: 2g cycles for a genus-g surface.
genus = along_min.GetOutput().GetFieldData().GetArray("Genus")
expected = 2 * int(sum(genus.GetTuple1(c) for c in range(genus.GetNumberOfTuples())))
sys.exit(0 if out.GetNumberOfCells() == expected else 1)
