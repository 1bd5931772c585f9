"""The pipeline under MPI (`mpiexec -np 2 pvbatch`) against a serial run (issue 4, parallel
ParaView): the global steps must see the whole surface, the per-vertex steps their piece.

    pvpython TestPluginMPI.py --plugin P --data D --write ref.json       # serial reference
    mpiexec -np 2 pvbatch TestPluginMPI.py --plugin P --data D --compare ref.json --ranks 2

Two layouts of the same genus-3 surface:
- "rank0": as read (the OFF reader produces the surface on rank 0, the other ranks get
  empty pieces). The cycles must equal the serial ones: same lengths, same generator edges
  (compared by coordinates); and no rank may fail (CTest fails the run on an "ERR|" line).
- "distributed": split into one piece per rank by RedistributeDataSet (checked: every rank
  holds points). The cycles must have the serial count, genus and lengths, and the pairing of
  the distributed run must be perfect.
"""

import argparse
import json
import sys

import paraview.simple
from paraview import servermanager as sm
from paraview.simple import LoadPlugin, OpenDataFile
from vtkmodules.vtkCommonCore import vtkIdList

MESH = "genus3.off"
GENUS = 3


def pipeline(surface):
    """reader output -> frame -> weights -> cycles -> pairing, each stage updated before the
    next is made (as Apply does), so the array selections take their XML defaults."""
    stages = {}
    source = surface
    for name in ("CurvatureFrame", "CurvatureEdgeWeights", "FundamentalCycles"):
        source.UpdatePipeline()
        source = getattr(paraview.simple, name)(Input=source)
        stages[name] = source
    source.UpdatePipeline()
    stages["CyclePairing"] = paraview.simple.CyclePairing(Surface=surface, Cycles=source)
    stages["CyclePairing"].UpdatePipeline()
    return stages


def summary(stages):
    """What a serial and a parallel run must agree on, independent of point numbering."""
    cycles = sm.Fetch(stages["FundamentalCycles"])
    lengths = cycles.GetCellData().GetArray("Length")
    points = cycles.GetPoints()
    generators = []
    # Point ids differ between layouts: describe each cycle by its rounded vertex
    # coordinates (the three smallest identify it among the 2g).
    ids = vtkIdList()
    for c in range(cycles.GetNumberOfCells()):
        cycles.GetCellPoints(c, ids)
        coords = sorted([round(x, 5) for x in points.GetPoint(ids.GetId(i))]
                        for i in range(ids.GetNumberOfIds() - 1))
        generators.append(coords[:3])
    genus = cycles.GetFieldData().GetArray("Genus")
    paired = sm.Fetch(stages["CyclePairing"])
    perfect = paired.GetFieldData().GetArray("PerfectMatching")
    return {
        "cycles": cycles.GetNumberOfCells(),
        "genus": sorted(int(genus.GetTuple1(i)) for i in range(genus.GetNumberOfTuples()))
        if genus is not None else [],
        "lengths": sorted(round(lengths.GetValue(i), 6) for i in range(lengths.GetNumberOfTuples()))
        if lengths is not None else [],
        "cycle_points": sorted(generators),
        "paired": paired.GetNumberOfCells(),
        "perfect_matching": perfect is not None and all(
            perfect.GetTuple1(i) != 0 for i in range(perfect.GetNumberOfTuples())),
    }


def run(data):
    reader = OpenDataFile("%s/%s" % (data, MESH))
    results = {"rank0": summary(pipeline(reader))}
    pieces = paraview.simple.RedistributeDataSet(Input=reader)
    surface = paraview.simple.ExtractSurface(Input=pieces)
    surface.UpdatePipeline()
    # Which rank holds each point: the redistribution must really have split the surface.
    owners = paraview.simple.ProcessIdScalars(Input=surface)
    owners.UpdatePipeline()
    ranks = sm.Fetch(owners).GetPointData().GetArray("ProcessId")
    results["distributed"] = summary(pipeline(surface))
    results["distributed"]["point_ranks"] = sorted(
        {int(ranks.GetTuple1(i)) for i in range(ranks.GetNumberOfTuples())})
    return results


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--write", help="write the serial reference here")
    parser.add_argument("--compare", help="compare with this serial reference")
    parser.add_argument("--ranks", type=int, default=1, help="ranks the run must have")
    args = parser.parse_args()

    ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    if ranks != args.ranks:
        raise AssertionError("running on %d ranks, expected %d" % (ranks, args.ranks))
    LoadPlugin(args.plugin, remote=False)
    results = run(args.data)
    print(json.dumps({k: {n: v for n, v in r.items() if n != "cycle_points"}
                      for k, r in results.items()}, sort_keys=True))

    if args.write:
        with open(args.write, "w") as f:
            json.dump(results, f)
        for layout, r in results.items():
            if r["cycles"] != 2 * GENUS:
                raise AssertionError("serial %s: %d cycles, expected %d"
                                     % (layout, r["cycles"], 2 * GENUS))
        return 0

    with open(args.compare) as f:
        reference = json.load(f)
    failures = []
    serial = reference["rank0"]
    got = results["rank0"]
    for key in ("cycles", "genus", "lengths", "cycle_points", "paired", "perfect_matching"):
        if got[key] != serial[key]:
            failures.append("rank0: %s differs from the serial run: %s vs %s"
                            % (key, str(got[key])[:120], str(serial[key])[:120]))
    got = results["distributed"]
    if got["point_ranks"] != list(range(ranks)):
        failures.append("distributed: points on ranks %s, expected every one of %d"
                        % (got["point_ranks"], ranks))
    for key in ("cycles", "genus", "lengths", "paired"):
        if got[key] != serial[key]:
            failures.append("distributed over %d ranks: %s is %s, serially %s"
                            % (ranks, key, got[key], serial[key]))
    if not got["perfect_matching"]:
        failures.append("distributed over %d ranks: no perfect matching of the cycles" % ranks)
    for failure in failures:
        print("FAIL " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    # Only a failure leaves by sys.exit: under pvbatch, rank 0 leaving that way skips MPI's
    # finalize and mpiexec reports the run as failed even when every check passed.
    status = main()
    if status:
        sys.exit(status)
