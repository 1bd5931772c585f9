"""Loads the CurvatureCycles plugin in pvpython (headless) and checks the pipeline through
ParaView's proxies: the .off reader registration, the property defaults and domains of the
server-manager XML, and the topology of the results on the bundled meshes of Testing/Data.

    Plugin/pvpython.sh Plugin/Testing/TestPluginPipeline.py --plugin <CurvatureCycles.so> \
        --data Testing/Data

Every check raises AssertionError with what differed; the exit code is non-zero on failure.
"""

import argparse
import os
import sys

import paraview.simple
from paraview import servermanager as sm
from paraview.simple import Delete, LoadPlugin, OpenDataFile
from vtkmodules.vtkCommonCore import vtkIdList

# Mesh, genus of each component (sorted), whether it has boundary loops; see
# Testing/Data/make_test_meshes.py for how each was made.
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


def check(condition, message):
    if not condition:
        raise AssertionError(message)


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
                "WiderTightening": 1, "BoundaryGenerators": 0, "RootPointId": -1}
    for prop, value in expected.items():
        got = cycles.GetPropertyValue(prop)
        check(got == value, "FundamentalCycles.%s defaults to %r, expected %r" % (prop, got, value))
    domain = cycles.GetProperty("TreeType").Available
    check(domain == ["Minimum Spanning Tree", "Breadth First", "Shortest Path"],
          "TreeType enumeration is %s" % domain)
    Delete(cycles)
    Delete(source)


def test_pipeline(data, name, genera, bounded):
    path = os.path.join(data, name)
    reader = OpenDataFile(path)
    check(reader is not None, "no reader for %s" % path)
    surface = sm.Fetch(reader)
    edges, boundary = mesh_edges(surface)
    check(bool(boundary) == bounded, "%s: %d boundary edges, but bounded=%s"
          % (name, len(boundary), bounded))

    cycles = paraview.simple.FundamentalCycles(Input=reader)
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

    if bounded:
        loops = boundary_loop_count(boundary)
        cycles.BoundaryGenerators = 1
        cycles.UpdatePipeline()
        check_cycles("%s (BoundaryGenerators)" % name, sm.Fetch(cycles, idx=0), edges, genera,
                     boundary_generators=loops - 1)
    Delete(cycles)
    Delete(reader)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True, help="path of CurvatureCycles.so")
    parser.add_argument("--data", required=True, help="the Testing/Data folder")
    args = parser.parse_args()

    # Without ns, LoadPlugin adds the plugin's proxies to paraview.simple itself.
    LoadPlugin(args.plugin, remote=False)
    for proxy in ("OFFReader", "FundamentalCycles"):
        check(hasattr(paraview.simple, proxy),
              "paraview.simple has no %s after loading %s" % (proxy, args.plugin))

    test_reader_registration(args.data)
    test_defaults()
    for name, genera, bounded in MESHES:
        test_pipeline(args.data, name, genera, bounded)
        print("ok %s: %d cycles" % (name, 2 * sum(genera)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
