"""The pipeline under MPI (`mpiexec -np 2 pvbatch`) against a serial run (issue 4, parallel
ParaView): the global steps gather the surface onto rank 0, the per-vertex steps work on
their piece with ghost rings.

    pvpython TestPluginMPI.py --plugin P --data D --write ref.json       # serial reference
    mpiexec -np 2 pvbatch TestPluginMPI.py --plugin P --data D --compare ref.json --ranks 2

Two layouts of each mesh (genus3.off, multi.vtp: genus 3; components of genus 1, 0, 2):
- "rank0": as read (the reader produces the surface on rank 0, the other ranks get empty
  pieces).
- "distributed": Global Point And Cell Ids, then RedistributeDataSet (one piece per rank),
  then ExtractSurface. The test checks that every rank holds a part, and not the whole, of
  the Curvature Frame's output (its own piece: per-rank point counts).

In both layouts the 2-rank run must equal the serial run of the same layout: the same cycles
(count, lengths within 1e-9, the vertex sequences as coordinates), genus, pairing; and in the
distributed layout, the frame (normals, directions, curvatures, turbulence, Singular) at
every point of every piece and the edge weights of every cell of every piece equal the
serial values at the same global point / cell id within 1e-9. A frame computed with too few
ghost rings differs at the points near a piece border, so this fails (checked by hand: one
ring fewer than vtkCurvatureFrame::GetRequiredGhostLevels()). CTest fails the run on an
"ERR|" line of any rank too.
"""

import argparse
import json
import os
import sys
import time

import paraview.simple
from paraview import servermanager as sm
from paraview.simple import LoadPlugin, OpenDataFile
from vtkmodules.vtkCommonCore import vtkIdList

# The tests' one checker (Testing/Python/checker.py), also under pvbatch.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "Testing", "Python"))
from checker import Checker  # noqa: E402

MESHES = {"genus3.off": 6, "multi.vtp": 6}  # mesh -> number of cycles (2g)
FRAME_ARRAYS = ("Normals", "MinCurvatureDirection", "MaxCurvatureDirection", "MinCurvature",
                "MaxCurvature", "FieldTurbulence", "Singular")
TOLERANCE = 1e-9


def pipeline(surface):
    """reader output -> frame -> weights -> cycles -> pairing, each stage updated before the
    next is made (as Apply does), so the array selections take their XML defaults."""
    stages = {}
    seconds = {}
    source = surface
    source.UpdatePipeline()
    for name in ("CurvatureFrame", "CurvatureEdgeWeights", "FundamentalCycles"):
        source = getattr(paraview.simple, name)(Input=source)
        start = time.perf_counter()
        source.UpdatePipeline()
        seconds[name] = round(time.perf_counter() - start, 3)
        stages[name] = source
    stages["CyclePairing"] = paraview.simple.CyclePairing(Surface=surface, Cycles=source)
    start = time.perf_counter()
    stages["CyclePairing"].UpdatePipeline()
    seconds["CyclePairing"] = round(time.perf_counter() - start, 3)
    stages["seconds"] = seconds
    return stages


def cycles_summary(stages):
    """The cycles in output order: lengths and vertex sequences as rounded coordinates (the
    point ids of the cycles output are its own)."""
    cycles = sm.Fetch(stages["FundamentalCycles"])
    lengths = cycles.GetCellData().GetArray("Length")
    points = cycles.GetPoints()
    sequences = []
    ids = vtkIdList()
    for c in range(cycles.GetNumberOfCells()):
        cycles.GetCellPoints(c, ids)
        sequences.append([[round(x, 6) for x in points.GetPoint(ids.GetId(i))]
                          for i in range(ids.GetNumberOfIds())])
    genus = cycles.GetFieldData().GetArray("Genus")
    paired = sm.Fetch(stages["CyclePairing"])
    perfect = paired.GetFieldData().GetArray("PerfectMatching")
    return {
        "cycles": cycles.GetNumberOfCells(),
        "genus": [int(genus.GetTuple1(i)) for i in range(genus.GetNumberOfTuples())]
        if genus is not None else [],
        "lengths": [lengths.GetValue(i) for i in range(lengths.GetNumberOfTuples())]
        if lengths is not None else [],
        "sequences": sequences,
        "paired": paired.GetNumberOfCells(),
        "perfect_matching": perfect is not None and all(
            perfect.GetTuple1(i) != 0 for i in range(perfect.GetNumberOfTuples())),
        "seconds": stages["seconds"],
    }


def by_global_id(data, association, names):
    """{global id: [values of the arrays]} over all points (cells) of all pieces; Fetch
    appends the pieces, so a point on two pieces is listed twice: both copies must agree."""
    attributes = data.GetPointData() if association == "points" else data.GetCellData()
    gids = attributes.GetGlobalIds()
    arrays = [attributes.GetArray(n) for n in names]
    missing = [n for n, a in zip(names, arrays) if a is None]
    if gids is None or missing:
        raise AssertionError("%s: no global ids or no arrays %s" % (association, missing))
    values = {}
    for i in range(gids.GetNumberOfTuples()):
        row = [x for a in arrays for x in a.GetTuple(i)]
        values.setdefault(str(int(gids.GetTuple1(i))), []).append(row)
    return values


def per_piece_summary(stages):
    """What the per-vertex steps gave on each piece, and how many points each rank held."""
    frame = stages["CurvatureFrame"]
    owners = paraview.simple.ProcessIdScalars(Input=frame)
    owners.UpdatePipeline()
    data = sm.Fetch(owners)
    ranks = data.GetPointData().GetArray("ProcessId")
    counts = {}
    for i in range(ranks.GetNumberOfTuples()):
        r = str(int(ranks.GetTuple1(i)))
        counts[r] = counts.get(r, 0) + 1
    weights = sm.Fetch(stages["CurvatureEdgeWeights"])
    return {
        "frame_points_per_rank": counts,
        "frame": by_global_id(data, "points", FRAME_ARRAYS),
        "weights": by_global_id(weights, "cells", ("EdgeWeights",)),
    }


def run(data):
    results = {}
    for mesh in MESHES:
        reader = OpenDataFile("%s/%s" % (data, mesh))
        results["%s rank0" % mesh] = cycles_summary(pipeline(reader))
        ids = paraview.simple.GenerateGlobalIds(Input=reader)
        pieces = paraview.simple.RedistributeDataSet(Input=ids)
        surface = paraview.simple.ExtractSurface(Input=pieces)
        surface.UpdatePipeline()
        whole = sm.Fetch(surface)
        stages = pipeline(surface)
        r = cycles_summary(stages)
        r.update(per_piece_summary(stages))
        r["surface_points"] = whole.GetPointData().GetGlobalIds().GetNumberOfTuples()
        r["surface_unique_points"] = len({int(whole.GetPointData().GetGlobalIds().GetTuple1(i))
                                          for i in range(r["surface_points"])})
        results["%s distributed" % mesh] = r
    return results


def compare_values(what, got, serial):
    """Every copy of every id in got equals the serial value within TOLERANCE."""
    worst, bad, first = 0.0, 0, None
    for gid, copies in got.items():
        if gid not in serial:
            bad += 1
            first = first or "id %s not in the serial run" % gid
            continue
        ref = serial[gid][0]
        for row in copies:
            d = max(abs(a - b) for a, b in zip(row, ref)) if len(row) == len(ref) else 1e300
            worst = max(worst, d)
            if d > TOLERANCE:
                bad += 1
                first = first or "id %s: %s vs %s" % (gid, row, ref)
    return worst, ("%s: %d values differ from the serial run by more than %g (max %g; first %s)"
                   % (what, bad, TOLERANCE, worst, first) if bad else None)


def compare_cycles(layout, got, serial, check):
    for key in ("cycles", "genus", "paired", "perfect_matching"):
        check(got[key] == serial[key], "%s: %s is %s, serially %s" % (layout, key, got[key],
                                                                     serial[key]))
    check(len(got["lengths"]) == len(serial["lengths"]) and all(
        abs(a - b) <= TOLERANCE for a, b in zip(got["lengths"], serial["lengths"])),
        "%s: lengths %s, serially %s" % (layout, got["lengths"], serial["lengths"]))
    for c, (a, b) in enumerate(zip(got["sequences"], serial["sequences"])):
        check(a == b, "%s: cycle %d has other vertices (%d vs %d serially)"
              % (layout, c, len(a), len(b)))


def check_serial(results, check):
    for mesh, count in MESHES.items():
        for layout in ("rank0", "distributed"):
            r = results["%s %s" % (mesh, layout)]
            check(r["cycles"] == count, "serial %s %s: %d cycles, expected %d"
                  % (mesh, layout, r["cycles"], count))
        # The global ids follow the reader's numbering, so both layouts agree serially.
        compare_cycles("serial %s distributed vs rank0" % mesh, results["%s distributed" % mesh],
                       results["%s rank0" % mesh], check)


def check_parallel(results, reference, ranks, check):
    measured = {}
    for layout, got in results.items():
        serial = reference[layout]
        compare_cycles("%d ranks, %s" % (ranks, layout), got, serial, check)
        if "frame" not in got:
            continue
        counts = got["frame_points_per_rank"]
        measured[layout] = {"frame points per rank": counts,
                            "surface points": got["surface_unique_points"]}
        check(sorted(counts) == [str(r) for r in range(ranks)],
              "%s: frame output on ranks %s, expected every one of %d"
              % (layout, sorted(counts), ranks))
        for r, n in counts.items():
            check(n < got["surface_unique_points"], "%s: rank %s holds %d frame points, the "
                  "whole surface has %d: not a piece" % (layout, r, n,
                                                         got["surface_unique_points"]))
        for what in ("frame", "weights"):
            check(len(got[what]) == len(serial[what]), "%s: %s on %d ids, serially %d"
                  % (layout, what, len(got[what]), len(serial[what])))
            worst, failure = compare_values("%s %s" % (layout, what), got[what], serial[what])
            measured[layout]["max |%s - serial|" % what] = worst
            check(not failure, failure)
    print(json.dumps(measured, sort_keys=True))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--write", help="write the serial reference here")
    parser.add_argument("--compare", help="compare with this serial reference")
    parser.add_argument("--ranks", type=int, default=1, help="ranks the run must have")
    args = parser.parse_args()

    check = Checker("TestPluginMPI.py")
    ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    if not check(ranks == args.ranks, "running on %d ranks, expected %d" % (ranks, args.ranks)):
        return check.result()
    LoadPlugin(args.plugin, remote=False)
    results = run(args.data)
    print(json.dumps({k: {n: v for n, v in r.items()
                          if n not in ("sequences", "frame", "weights")}
                      for k, r in results.items()}, sort_keys=True))

    if args.write:
        with open(args.write, "w") as f:
            json.dump(results, f)
        check_serial(results, check)
    else:
        with open(args.compare) as f:
            reference = json.load(f)
        check_parallel(results, reference, ranks, check)
    return check.result()


if __name__ == "__main__":
    # Only a failure leaves by sys.exit: under pvbatch, rank 0 leaving that way skips MPI's
    # finalize and mpiexec reports the run as failed even when every check passed.
    status = main()
    if status:
        sys.exit(status)
