#!/usr/bin/env python3
"""Fundamental cycles of a mesh file from Python, the shortest useful pipeline.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \
        Examples/Python/fundamental_cycles.py Testing/Data/genus3.off cycles.vtp
"""
import sys

from curvaturecycles import vtkFundamentalCycles, vtkOFFReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

source, target = sys.argv[1], sys.argv[2]

reader = vtkOFFReader()
reader.SetFileName(source)

cycles = vtkFundamentalCycles()
cycles.SetInputConnection(reader.GetOutputPort())
cycles.SetTreeTypeToMinimumSpanningTree()   # the paper's choice; also BreadthFirst, ShortestPath
cycles.TightenOn()                          # triangle shortcuts (Sec. 3.3)
cycles.Update()

out = cycles.GetOutput()
genus = out.GetFieldData().GetArray("Genus")
for c in range(genus.GetNumberOfTuples()):
    print("component %d: genus %d" % (c, genus.GetTuple1(c)))
length = out.GetCellData().GetArray("Length")
for i in range(out.GetNumberOfCells()):
    print("cycle %d: %d edges, length %.4f" % (i, out.GetCell(i).GetNumberOfPoints() - 1, length.GetTuple1(i)))

writer = vtkXMLPolyDataWriter()
writer.SetInputConnection(cycles.GetOutputPort())
writer.SetFileName(target)
writer.Write()

# The example's own check: a genus-g surface has 2g cycles.
expected = 2 * int(sum(genus.GetTuple1(c) for c in range(genus.GetNumberOfTuples())))
sys.exit(0 if out.GetNumberOfCells() == expected else 1)
