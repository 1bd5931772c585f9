"""Loads the CurvatureCycles plugin in pvpython (headless) and checks the pipeline through
ParaView's proxies: the .off reader registration, the property defaults and domains of the
server-manager XML, and the topology of the results on the bundled meshes of Testing/Data.

    Plugin/pvpython.sh Plugin/Testing/TestPluginPipeline.py --plugin <CurvatureCycles.so> \
        --data Testing/Data

Each failed check prints what differed (Testing/Python/checker.py); the exit code is non-zero
on failure.
"""

import argparse
import os
import sys

import paraview.simple
from paraview import servermanager as sm
from paraview.simple import Delete, LoadPlugin, OpenDataFile
from vtkmodules.vtkCommonCore import vtkIdList

# The tests' one checker (Testing/Python/checker.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "Testing", "Python"))
from checker import Checker  # noqa: E402

# Mesh, genus of each component (sorted), whether it has boundary loops; see
# Testing/Meshes/make_test_meshes.py for how each was made.
MESHES = [
    ("torus.off", [1], False),
    ("genus3.off", [3], False),
    ("multi.vtp", [0, 1, 2], False),
    ("bounded.ply", [1], True),
]

CYCLE_CELL_ARRAYS = {"CycleId", "Component", "EdgeCount", "Length", "GeneratorEdge",
                     "BoundaryLoop"}
COMPONENT_FIELD_ARRAYS = {"Genus", "BoundaryLoops", "EulerCharacteristic", "ComponentValid"}
DECOMPOSITION_CELL_ARRAYS = {"EdgeRole", "CandidateLength"}
GENERATOR_EDGE = 2  # vtkFundamentalCycles::GENERATOR_EDGE
FRAME_POINT_ARRAYS = {"MinCurvatureDirection", "MaxCurvatureDirection", "Normals",
                      "MinCurvature", "MaxCurvature", "FieldTurbulence", "Singular",
                      "SingularKind"}


check = Checker("TestPluginPipeline")


def array_names(attributes):
    return {attributes.GetArrayName(i) for i in range(attributes.GetNumberOfArrays())}


def values(array):
    n, k = array.GetNumberOfTuples(), array.GetNumberOfComponents()
    if k == 1:
        return [array.GetValue(i) for i in range(n)]
    return [tuple(array.GetComponent(i, j) for j in range(k)) for i in range(n)]


def mesh_edges(poly):
    """Undirected edges of the polygons of a vtkPolyData, and the edges used once
    (boundary), computed here independently of the filters."""
    count = {}
    polys = poly.GetPolys()
    ids = vtkIdList()
    polys.InitTraversal()
    while polys.GetNextCell(ids):
        n = ids.GetNumberOfIds()
        for i in range(n):
            a, b = ids.GetId(i), ids.GetId((i + 1) % n)
            key = (min(a, b), max(a, b))
            count[key] = count.get(key, 0) + 1
    return set(count), {e for e, c in count.items() if c == 1}


def boundary_loop_count(boundary):
    """Connected components of the boundary edges (each is one loop on a manifold)."""
    parent = {}

    def find(v):
        while parent.setdefault(v, v) != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for a, b in boundary:
        parent[find(a)] = find(b)
    return len({find(v) for v in parent})


def check_cycles(name, cycles, edges, genera, boundary_generators=0):
    """The cycles are closed walks along mesh edges, 2g of them (plus boundary loops)."""
    n = cycles.GetNumberOfCells()
    expected = 2 * sum(genera) + boundary_generators
    check(n == expected, "%s: %d cycles, expected %d (genera %s)" % (name, n, expected, genera))
    check(CYCLE_CELL_ARRAYS <= array_names(cycles.GetCellData()),
          "%s: cycle cell arrays %s lack %s" % (name, sorted(array_names(cycles.GetCellData())),
                                                sorted(CYCLE_CELL_ARRAYS)))
    check("vtkOriginalPointIds" in array_names(cycles.GetPointData()),
          "%s: cycles have no vtkOriginalPointIds point data" % name)
    check(COMPONENT_FIELD_ARRAYS <= array_names(cycles.GetFieldData()),
          "%s: field data %s lacks %s" % (name, sorted(array_names(cycles.GetFieldData())),
                                          sorted(COMPONENT_FIELD_ARRAYS)))
    genus = sorted(int(g) for g in values(cycles.GetFieldData().GetArray("Genus")))
    check(genus == sorted(genera), "%s: Genus field data %s, expected %s" % (name, genus, genera))
    check(sorted(values(cycles.GetCellData().GetArray("CycleId"))) == list(range(n)),
          "%s: CycleId is not 0..%d" % (name, n - 1))

    original = cycles.GetPointData().GetArray("vtkOriginalPointIds")
    edge_count = cycles.GetCellData().GetArray("EdgeCount")
    ids = vtkIdList()
    for c in range(n):
        cycles.GetCellPoints(c, ids)
        walk = [int(original.GetValue(ids.GetId(i))) for i in range(ids.GetNumberOfIds())]
        check(len(walk) >= 4 and walk[0] == walk[-1],
              "%s: cycle %d is not a closed polyline: %s..." % (name, c, walk[:6]))
        check(int(edge_count.GetValue(c)) == len(walk) - 1,
              "%s: cycle %d EdgeCount %d but %d segments" % (name, c, edge_count.GetValue(c),
                                                               len(walk) - 1))
        for a, b in zip(walk, walk[1:]):
            check((min(a, b), max(a, b)) in edges,
                  "%s: cycle %d steps from point %d to %d, which is not a mesh edge"
                  % (name, c, a, b))


def check_decomposition(name, decomposition, edges, genera):
    check(DECOMPOSITION_CELL_ARRAYS <= array_names(decomposition.GetCellData()),
          "%s: decomposition cell arrays %s lack %s"
          % (name, sorted(array_names(decomposition.GetCellData())),
             sorted(DECOMPOSITION_CELL_ARRAYS)))
    check(decomposition.GetNumberOfCells() == len(edges),
          "%s: decomposition has %d lines for %d mesh edges"
          % (name, decomposition.GetNumberOfCells(), len(edges)))
    roles = values(decomposition.GetCellData().GetArray("EdgeRole"))
    generators = sum(1 for r in roles if r == GENERATOR_EDGE)
    check(generators == 2 * sum(genera),
          "%s: %d generator edges, expected 2g = %d" % (name, generators, 2 * sum(genera)))


def generator_edges(cycles):
    return sorted(tuple(sorted(int(v) for v in e))
                  for e in values(cycles.GetCellData().GetArray("GeneratorEdge")))


def test_reader_registration(data):
    path = os.path.join(data, "torus.off")
    reader = OpenDataFile(path)
    check(reader is not None, "OpenDataFile found no reader for %s" % path)
    check(reader.GetXMLName() == "OFFReader",
          "OpenDataFile chose %s for .off, not the plugin's OFFReader" % reader.GetXMLName())
    reader.UpdatePipeline()
    info = reader.GetDataInformation()
    with open(path) as f:
        header = [line for line in f if line.strip() and not line.startswith("#")][:2]
    nv, nf = (int(x) for x in header[1].split()[:2])
    check(info.GetNumberOfPoints() == nv and info.GetNumberOfCells() == nf,
          "OFFReader read %d points, %d cells; the header says %d, %d"
          % (info.GetNumberOfPoints(), info.GetNumberOfCells(), nv, nf))
    Delete(reader)


def test_defaults():
    """The XML defaults agree with the class defaults documented in the headers."""
    source = paraview.simple.Sphere()
    cycles = paraview.simple.FundamentalCycles(Input=source)
    expected = {"TreeType": "Minimum Spanning Tree", "WeightMode": "Edge Length",
                "LengthMeasure": "Geometric", "SelectionMethod": "Matroid", "Tighten": 1,
                "WiderTightening": 1, "BoundaryGenerators": 0, "RootPointId": -1,
                "MergeDuplicatePoints": 0, "MergeTolerance": 1e-9, "SplitNonManifold": 0}
    for prop, value in expected.items():
        got = cycles.GetPropertyValue(prop)
        check(got == value, "FundamentalCycles.%s defaults to %r, expected %r" % (prop, got, value))
    domain = cycles.GetProperty("TreeType").Available
    check(domain == ["Minimum Spanning Tree", "Breadth First", "Shortest Path"],
          "TreeType enumeration is %s" % domain)
    Delete(cycles)
    Delete(source)


def create(name, **inputs):
    """A plugin filter, created the way the GUI does it: its inputs are up to date, so the
    array-selection domains see the arrays and pick their XML defaults. `name` is the one
    paraview.simple makes of the label ("Curvature Cycles (all steps)":
    CurvatureCyclesallsteps)."""
    for proxy in inputs.values():
        proxy.UpdatePipeline()
    return getattr(paraview.simple, name)(**inputs)


def check_frame(name, frame):
    names = array_names(sm.Fetch(frame).GetPointData())
    check(FRAME_POINT_ARRAYS <= names, "%s: Curvature Frame point data %s lacks %s"
          % (name, sorted(names), sorted(FRAME_POINT_ARRAYS - names)))


def check_weights(name, weights, surface, edges):
    check(weights.DirectionField[1] == "MinCurvatureDirection" and weights.HubFlags[1] == "Singular",
          "%s: Curvature Edge Weights defaults to the fields %s and %s"
          % (name, weights.DirectionField, weights.HubFlags))
    weighted = sm.Fetch(weights, idx=0)
    array = weighted.GetCellData().GetArray("EdgeWeights")
    check(array is not None and array.GetNumberOfTuples() == surface.GetNumberOfCells()
          and array.GetNumberOfComponents() >= 3,
          "%s: no EdgeWeights cell array with one tuple per cell and a component per side" % name)
    ranges = [array.GetRange(k) for k in range(array.GetNumberOfComponents())]
    lo, hi = min(r[0] for r in ranges), max(r[1] for r in ranges)
    check(0.0 <= lo and hi <= 1.5707963267948966 + 1e-12,
          "%s: EdgeWeights outside [0, pi/2]: [%g, %g]" % (name, lo, hi))
    lines = sm.Fetch(weights, idx=1)
    check(lines.GetNumberOfCells() == len(edges) and
          lines.GetCellData().GetArray("EdgeWeight") is not None,
          "%s: Edge Lines has %d cells (mesh edges: %d) or no EdgeWeight"
          % (name, lines.GetNumberOfCells(), len(edges)))


def intersection_matrix(output):
    array = output.GetFieldData().GetArray("IntersectionMatrix")
    n = output.GetNumberOfCells()
    check(array is not None and array.GetNumberOfTuples() == n and
          array.GetNumberOfComponents() == n,
          "IntersectionMatrix is not %d x %d" % (n, n))
    return [[int(round(array.GetComponent(i, j))) for j in range(n)] for i in range(n)]


def check_pairs(name, output, expected_cycles, complete_basis):
    """Sec. 4: partners cross an odd number of times, the crossing form is antisymmetric;
    for a complete basis partners cross +-1 and all other pairs 0."""
    n = output.GetNumberOfCells()
    check(n == expected_cycles, "%s: %d cycles after pairing, expected %d"
          % (name, n, expected_cycles))
    names = array_names(output.GetCellData())
    check({"PairId", "PairedCycleId", "SourceSet"} <= names,
          "%s: pairing cell data %s" % (name, sorted(names)))
    partner = [int(v) for v in values(output.GetCellData().GetArray("PairedCycleId"))]
    pair = [int(v) for v in values(output.GetCellData().GetArray("PairId"))]
    m = intersection_matrix(output)
    for i in range(n):
        j = partner[i]
        check(0 <= j < n and partner[j] == i and pair[i] == pair[j] and j != i,
              "%s: cycle %d has partner %d (whose partner is %s)"
              % (name, i, j, partner[j] if 0 <= j < n else None))
        check(m[i][j] % 2 == 1, "%s: partners %d, %d cross %d times" % (name, i, j, m[i][j]))
        for k in range(n):
            check(m[i][k] == -m[k][i], "%s: crossings not antisymmetric at %d, %d" % (name, i, k))
            if complete_basis and k != j:
                check(m[i][k] == 0, "%s: non-partners %d, %d cross %d" % (name, i, k, m[i][k]))
        if complete_basis:
            check(abs(m[i][j]) == 1, "%s: partners %d, %d cross %d" % (name, i, j, m[i][j]))


def flag(output, name, index=0):
    array = output.GetFieldData().GetArray(name)
    check(array is not None, "no field data %s" % name)
    return array.GetTuple1(index) != 0  # char arrays: GetValue would give a character


def cell_values(output, name):
    array = output.GetCellData().GetArray(name)
    return values(array) if array is not None else None


def test_curvature_aware(data):
    """Curvature Edge Weights' Weights Nearer (issue 12) through the proxies: the same weights
    whichever of Weights and Direction Field changed last (vtkPVCurvatureEdgeWeights resolves
    the field when it runs); back to Angle To Direction Field, the array chosen; Fundamental
    Cycles' shortest basis on them gives the cycles of Curvature Cycles (all steps) with
    Weighting Nearer Angle, Second Set None, Basis Method Shortest. Then what Show() makes of
    the all-in-one filter's outputs (the representation hints): the cycles as the plugin's
    CurvatureCyclesRepresentation, coloured by PairId (paired) or CycleId (one unpaired set),
    4-pixel tubes (the GUI test GuiRecipe checks what Apply shows and hides)."""
    reader = OpenDataFile(os.path.join(data, "genus3.off"))
    frame = create("CurvatureFrame", Input=reader)
    check(frame.GetProperty("Estimator") is not None, "Curvature Frame has no Estimator")
    nearer = create("CurvatureEdgeWeights", Input=frame)
    check(nearer.Weights == "Angle To Direction Field" and
          nearer.GetProperty("Weights").Available == ["Angle To Direction Field", "Nearer"],
          "Curvature Edge Weights: Weights %r, entries %s"
          % (nearer.Weights, nearer.GetProperty("Weights").Available))
    nearer.Weights = "Nearer"
    nearer.UpdatePipeline()
    reference = cell_values(sm.Fetch(nearer, idx=0), "EdgeWeights")
    check(reference is not None and max(max(t) for t in reference) <= 0.7853981633974483 + 1e-12,
          "Weights Nearer: EdgeWeights in [0, pi/4]")
    # Both changed before one update, in either order: the same Nearer weights.
    for first, second in (("Weights", "DirectionField"), ("DirectionField", "Weights")):
        other = create("CurvatureEdgeWeights", Input=frame)
        assignments = {"Weights": "Nearer",
                       "DirectionField": ["POINTS", "MaxCurvatureDirection"]}
        setattr(other, first, assignments[first])
        setattr(other, second, assignments[second])
        other.UpdatePipeline()
        check(cell_values(sm.Fetch(other, idx=0), "EdgeWeights") == reference,
              "Weights Nearer with Direction Field MaxCurvatureDirection (%s set first): "
              "not the Nearer weights" % first)
        # Back to the angle to the chosen field: the MaxCurvatureDirection weights.
        other.Weights = "Angle To Direction Field"
        other.UpdatePipeline()
        along_max = create("CurvatureEdgeWeights", Input=frame)
        along_max.DirectionField = ["POINTS", "MaxCurvatureDirection"]
        along_max.UpdatePipeline()
        check(cell_values(sm.Fetch(other, idx=0), "EdgeWeights") ==
              cell_values(sm.Fetch(along_max, idx=0), "EdgeWeights"),
              "Weights back to Angle To Direction Field (%s set first): not the weights along "
              "the chosen MaxCurvatureDirection" % first)
        Delete(along_max)
        Delete(other)

    shortest = create("FundamentalCycles", Input=nearer)
    shortest.BasisMethod = "Shortest"
    shortest.UpdatePipeline()
    allsteps = create("CurvatureCyclesallsteps", Input=reader)
    allsteps.Weighting = "Nearer Angle"
    allsteps.SecondSet = "None"
    allsteps.BasisMethod = "Shortest"
    allsteps.Pair = 0
    allsteps.UpdatePipeline()
    separate, together = sm.Fetch(shortest, idx=0), sm.Fetch(allsteps, idx=0)
    check(separate.GetNumberOfCells() == 6 and
          cell_values(separate, "Length") == cell_values(together, "Length"),
          "Curvature Cycles (all steps) Nearer Angle + Shortest: lengths %s, the separate "
          "filters' %s" % (cell_values(together, "Length"), cell_values(separate, "Length")))

    view = paraview.simple.CreateRenderView()
    shown = []
    for pair, array in ((0, "CycleId"), (1, "PairId")):
        cycles = create("CurvatureCyclesallsteps", Input=reader)
        cycles.Weighting = "Nearer Angle"
        cycles.SecondSet = "None"
        cycles.BasisMethod = "Shortest"
        cycles.Pair = pair
        cycles.UpdatePipeline()
        rep = paraview.simple.Show(cycles, view)
        check(rep.SMProxy.GetXMLName() == "CurvatureCyclesRepresentation" and
              list(rep.ColorArrayName) == ["CELLS", array] and rep.LineWidth == 4.0 and
              rep.RenderLinesAsTubes == 1,
              "Curvature Cycles (all steps), Pair %d: shown as %s, coloured by %s, %g pixels, "
              "tubes %d; expected CurvatureCyclesRepresentation, CELLS %s, 4, 1"
              % (pair, rep.SMProxy.GetXMLName(), list(rep.ColorArrayName), rep.LineWidth,
                 rep.RenderLinesAsTubes, array))
        shown.append(cycles)
    for proxy in shown + [allsteps, shortest, nearer, frame, reader]:
        Delete(proxy)
    Delete(view)


def test_pipeline(data, name, genera, bounded):
    """reader -> Curvature Frame -> Curvature Edge Weights -> Fundamental Cycles ->
    Cycle Pairing, as a user builds it in ParaView."""
    path = os.path.join(data, name)
    reader = OpenDataFile(path)
    check(reader is not None, "no reader for %s" % path)
    surface = sm.Fetch(reader)
    edges, boundary = mesh_edges(surface)
    check(bool(boundary) == bounded, "%s: %d boundary edges, but bounded=%s"
          % (name, len(boundary), bounded))

    frame = create("CurvatureFrame", Input=reader)
    check_frame(name, frame)
    weights = create("CurvatureEdgeWeights", Input=frame)
    check_weights(name, weights, surface, edges)
    cycles = create("FundamentalCycles", Input=weights)
    check(cycles.EdgeWeights == ["CELLS", "EdgeWeights"],
          "%s: Fundamental Cycles defaults to the weights %s" % (name, cycles.EdgeWeights))
    cycles.UpdatePipeline()
    check_cycles(name, sm.Fetch(cycles, idx=0), edges, genera)
    check_decomposition(name, sm.Fetch(cycles, idx=1), edges, genera)
    reference = generator_edges(sm.Fetch(cycles, idx=0))

    # Sec. 3.4: the paper's repeated-bridge greedy and the matroid greedy pick the same
    # generators; and any spanning tree gives 2g cycles.
    cycles.SelectionMethod = "Repeated Bridges"
    cycles.UpdatePipeline()
    other = generator_edges(sm.Fetch(cycles, idx=0))
    check(other == reference, "%s: Repeated Bridges chose %s, Matroid %s"
          % (name, other[:4], reference[:4]))
    cycles.SelectionMethod = "Matroid"
    for tree in ("Breadth First", "Shortest Path"):
        cycles.TreeType = tree
        cycles.UpdatePipeline()
        check_cycles("%s (%s)" % (name, tree), sm.Fetch(cycles, idx=0), edges, genera)
    cycles.TreeType = "Minimum Spanning Tree"

    # Sec. 4.1: pair one set; Sec. 4.2: merge the minimum and maximum curvature sets.
    n = 2 * sum(genera)
    pairing = create("CyclePairing", Surface=reader, Cycles=cycles)
    paired = sm.Fetch(pairing)
    check(flag(paired, "PerfectMatching"), "%s: no perfect matching of the cycles" % name)
    check_pairs(name, paired, n, flag(paired, "CompleteBasis"))
    weights_max = create("CurvatureEdgeWeights", Input=frame)
    weights_max.DirectionField = ["POINTS", "MaxCurvatureDirection"]
    cycles_max = create("FundamentalCycles", Input=weights_max)
    check_cycles("%s (max)" % name, sm.Fetch(cycles_max, idx=0), edges, genera)
    merge = create("CyclePairing", Surface=reader, Cycles=cycles, SecondCycles=cycles_max)
    merged = sm.Fetch(merge)
    if flag(merged, "Merged"):
        check(flag(merged, "MergeVerified"), "%s: merged set not verified" % name)
        check_pairs("%s (merged)" % name, merged, n, True)
    else:
        reason = merged.GetFieldData().GetAbstractArray("MergeReason").GetValue(0)
        check(reason != "", "%s: not merged and no MergeReason" % name)
        check_pairs("%s (fallback)" % name, merged, n, False)

    if bounded:
        loops = boundary_loop_count(boundary)
        cycles.BoundaryGenerators = 1
        cycles.UpdatePipeline()
        check_cycles("%s (BoundaryGenerators)" % name, sm.Fetch(cycles, idx=0), edges, genera,
                     boundary_generators=loops - 1)
    for proxy in (merge, cycles_max, weights_max, pairing, cycles, weights, frame, reader):
        Delete(proxy)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True, help="path of CurvatureCycles.so")
    parser.add_argument("--data", required=True, help="the Testing/Data folder")
    args = parser.parse_args()

    # Without ns, LoadPlugin adds the plugin's proxies to paraview.simple itself.
    LoadPlugin(args.plugin, remote=False)
    for proxy in ("OFFReader", "CurvatureFrame", "CurvatureEdgeWeights", "FundamentalCycles",
                  "CyclePairing"):
        check(hasattr(paraview.simple, proxy),
              "paraview.simple has no %s after loading %s" % (proxy, args.plugin))

    test_reader_registration(args.data)
    test_defaults()
    test_curvature_aware(args.data)
    print("%s curvature-aware: Weights Nearer, the all-in-one filter, its display"
          % ("FAILED" if check.failures else "ok"))
    for name, genera, bounded in MESHES:
        test_pipeline(args.data, name, genera, bounded)
        print("%s %s: %d cycles, paired" % ("FAILED" if check.failures else "ok", name,
                                             2 * sum(genera)))
    return check.result()


if __name__ == "__main__":
    sys.exit(main())
