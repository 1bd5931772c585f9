"""vtkCyclePairing from Python: pairs of a torus cycle set and of two tori, the
intersection matrix in field data (antisymmetric, determinant 1), and the merge of
two weightings into a verified mixed basis (SourceSet 0 and 1 in every pair)."""
import sys

from checker import Checker
from mesh_makers import torus

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from curvaturecycles import vtkCyclePairing, vtkFundamentalCycles


def append(a, b):
    out = vtkPolyData()
    points = vtkPoints()
    polys = vtkCellArray()
    for part in (a, b):
        base = points.GetNumberOfPoints()
        for p in range(part.GetNumberOfPoints()):
            points.InsertNextPoint(part.GetPoint(p))
        for c in range(part.GetNumberOfCells()):
            ids = part.GetCell(c).GetPointIds()
            polys.InsertNextCell(4, [base + ids.GetId(k) for k in range(4)])
    out.SetPoints(points)
    out.SetPolys(polys)
    return out


def with_weights(surface, favour_u):
    """Sides 0 and 2 of every quad run along u: prefer them (or the others)."""
    pd = vtkPolyData()
    pd.DeepCopy(surface)
    w = vtkDoubleArray()
    w.SetName("EdgeWeights")
    w.SetNumberOfComponents(4)
    for _ in range(pd.GetNumberOfCells()):
        along_u = 0.1 if favour_u else 1.0
        w.InsertNextTuple4(along_u, 1.1 - along_u, along_u, 1.1 - along_u)
    pd.GetCellData().AddArray(w)
    return pd


def field(out, name):
    return out.GetFieldData().GetArray(name)


def flag(out, name):
    """First value of a field-data flag (vtkCharArray: read as a number)."""
    return int(field(out, name).GetTuple1(0))


def determinant(rows):
    n = len(rows)
    if n == 0:
        return 1
    total = 0
    for j in range(n):
        minor = [r[:j] + r[j + 1:] for r in rows[1:]]
        total += (-1) ** j * rows[0][j] * determinant(minor)
    return total


def check_pairing(check, out, genus, label):
    n = out.GetNumberOfCells()
    matrix = field(out, "IntersectionMatrix")
    rows = [[int(matrix.GetComponent(i, j)) for j in range(n)] for i in range(n)]
    check(n == 2 * genus and matrix.GetNumberOfTuples() == n,
          "%s: expected %d cycles, got %d" % (label, 2 * genus, n))
    check(all(rows[i][j] == -rows[j][i] for i in range(n) for j in range(n))
          and determinant(rows) == 1,
          "%s: matrix not antisymmetric with determinant 1: %s" % (label, rows))
    pair_id = out.GetCellData().GetArray("PairId")
    partner = out.GetCellData().GetArray("PairedCycleId")
    for i in range(n):
        j = int(partner.GetValue(i))
        check(j >= 0 and int(partner.GetValue(j)) == i
              and pair_id.GetValue(i) == pair_id.GetValue(j) and rows[i][j] % 2 == 1,
              "%s: cycle %d has no mutual odd partner" % (label, i))


def main():
    check = Checker("TestCyclePairing.py")
    for label, surface, genus in (("torus", torus(12, 8), 1),
                                  ("two tori", append(torus(10, 6), torus(8, 6, shift=6.0)), 2)):
        sets = []
        for favour_u in (True, False):
            weighted = with_weights(surface, favour_u)
            cycles = vtkFundamentalCycles()
            cycles.SetInputData(weighted)
            cycles.Update()
            sets.append(cycles)
        pairing = vtkCyclePairing()
        pairing.SetInputData(0, surface)
        pairing.SetInputConnection(1, sets[0].GetOutputPort(0))
        pairing.Update()
        out = pairing.GetOutput()
        check_pairing(check, out, genus, label)
        print(label, "canonical schema", flag(out, "CanonicalSchema"),
              "complete basis", flag(out, "CompleteBasis"))

        merge = vtkCyclePairing()
        merge.SetInputData(0, surface)
        merge.SetInputConnection(1, sets[0].GetOutputPort(0))
        merge.SetInputConnection(2, sets[1].GetOutputPort(0))
        merge.Update()
        merged = merge.GetOutput()
        check_pairing(check, merged, genus, label + " merge")
        source = merged.GetCellData().GetArray("SourceSet")
        partner = merged.GetCellData().GetArray("PairedCycleId")
        mixed = all(source.GetValue(i) != source.GetValue(int(partner.GetValue(i)))
                    for i in range(merged.GetNumberOfCells()))
        check(flag(merged, "Merged") == 1 and flag(merged, "MergeVerified") == 1 and mixed,
              "%s: merge failed: %s"
              % (label, merged.GetFieldData().GetAbstractArray("MergeReason").GetValue(0)))
        print(label, "merged", flag(merged, "Merged"))
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
