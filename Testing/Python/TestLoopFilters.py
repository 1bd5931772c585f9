"""vtkHandleTunnelLoops, vtkRemoveSmallHandles and vtkCutToDisk from Python on a torus:
the two basis loops are one handle (it winds once around the tube, never around the axis)
and one tunnel (the reverse), measured here from their points; removing loops shorter than
5 (the meridian is 4.4, the inner parallel 8.2) leaves a sphere (Euler characteristic 2);
cutting to a disk gives Euler characteristic 1 with one boundary loop."""
import math
import sys

from checker import Checker
from surface_topology import topology
from mesh_makers import torus

from curvaturecycles import vtkCutToDisk, vtkHandleTunnelLoops, vtkRemoveSmallHandles

R, r = 2.0, 0.7


def windings(pd, cell):
    """Turns of a closed polyline around the z axis and around the torus's tube."""
    ids = pd.GetCell(cell).GetPointIds()
    pts = [pd.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())]
    axis = tube = 0.0
    for p, q in zip(pts, pts[1:]):
        da = math.atan2(q[1], q[0]) - math.atan2(p[1], p[0])
        dt = (math.atan2(q[2], math.hypot(q[0], q[1]) - R) -
              math.atan2(p[2], math.hypot(p[0], p[1]) - R))
        axis += (da + math.pi) % (2 * math.pi) - math.pi
        tube += (dt + math.pi) % (2 * math.pi) - math.pi
    return round(axis / (2 * math.pi)), round(tube / (2 * math.pi))


check = Checker("TestLoopFilters")


def main():
    surface = torus(24, 12, triangles=True)

    loops = vtkHandleTunnelLoops()
    loops.SetInputData(surface)
    loops.Update()
    out = loops.GetOutput()
    types = out.GetCellData().GetArray("LoopType")
    if check(out.GetNumberOfCells() == 2 and types is not None,
             "basis: expected 2 loops with LoopType"):
        for c in range(2):
            axis, tube = windings(out, c)
            expected = 0 if axis == 0 and abs(tube) == 1 else (1 if abs(axis) == 1 and tube == 0 else 2)
            check(types.GetValue(c) == expected, "loop %d: LoopType %d, windings (axis %d, tube %d)"
                  % (c, types.GetValue(c), axis, tube))
        matrix = out.GetFieldData().GetArray("LinkingMatrix")
        values = sorted(abs(matrix.GetComponent(i, j)) for i in range(2) for j in range(2))
        check(values == [0, 0, 0, 1],
              "LinkingMatrix of a handle and a tunnel: one entry +-1, got %s" % values)

    remove = vtkRemoveSmallHandles()
    remove.SetInputData(surface)
    remove.SetMaximumLoopLength(5.0)
    remove.Update()
    repaired = remove.GetOutput()
    fd = repaired.GetFieldData()
    check((fd.GetArray("GenusBefore").GetValue(0), fd.GetArray("GenusAfter").GetValue(0),
           fd.GetArray("RemovedLoops").GetValue(0)) == (1, 0, 1),
          "removal: expected genus 1 -> 0 with one loop cut")
    check(topology(repaired) == (2, 0),
          "removal: expected a closed sphere, got %s" % (topology(repaired),))
    check(remove.GetOutput(1).GetCellData().GetArray("LoopType").GetValue(0) == 0,
          "removal: the loop cut is the handle (the meridian)")

    cut = vtkCutToDisk()
    cut.SetInputData(surface)
    cut.Update()
    check(topology(cut.GetOutput(0)) == (1, 1),
          "cut: expected a disk, got %s" % (topology(cut.GetOutput(0)),))
    check(cut.GetOutput(1).GetCellData().GetArray("SeamId") is not None,
          "cut: seam lines without SeamId")
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
