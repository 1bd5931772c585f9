"""The curvature-aware recipe as ParaView users run it (issues 12 item 4, 16 item 2), timed in
pvpython (builtin session, so every filter runs in this process):

- "separate": Curvature Frame -> Curvature Edge Weights (Weights Nearer) -> Fundamental Cycles
  (Basis Method Shortest), three proxies, each converting and preparing the surface itself;
- "all steps": Curvature Cycles (all steps) with Weighting Nearer Angle, Second Set None,
  Basis Method Shortest, Pair off: the same cycles from one request on a surface prepared once;
- with --optimal, "all steps, Globally Optimal": the same with Field Smoothing Globally Optimal.

Each is a fresh pipeline on an already read surface, run once, then --repeat times more
(its first filter's VTK object modified each time, so everything reruns); the figures are the medians of wall and CPU seconds
(time.process_time: every thread of the process). The cycles' count and total length are
printed, and the separate and all-in-one runs must agree (else the exit code is 1).

    xvfb-run -a Plugin/pvpython.sh Testing/Benchmarks/BenchParaViewRecipe.py \
        --plugin build/plugin/lib/paraview-5.11/plugins/CurvatureCycles/CurvatureCycles.so \
        MESH.off [--repeat 3] [--optimal]

(pvpython needs no display for this: `Plugin/pvpython.sh` alone is enough.)
"""

import argparse
import os
import statistics
import sys
import time

import paraview.simple as pvs
from paraview import servermanager as sm


def cycles_summary(proxy):
    output = sm.Fetch(proxy, idx=0)
    lengths = output.GetCellData().GetArray("Length")
    total = sum(lengths.GetValue(i) for i in range(lengths.GetNumberOfTuples())) if lengths else 0
    return output.GetNumberOfCells(), total


def timed(update, repeat):
    walls, cpus = [], []
    for _ in range(repeat):
        wall, cpu = time.perf_counter(), time.process_time()
        update()
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
    return statistics.median(walls), statistics.median(cpus)


def rerun_timed(first, last, proxies, repeat):
    """Updates last once, then the median wall and CPU seconds of `repeat` reruns of every
    stage from first to last, and last's cycles summary; the proxies are deleted after."""
    last.UpdatePipeline()

    def update():
        # Every stage reruns: the first stage's VTK object is modified (builtin session), and
        # its proxy and those downstream marked out of date.
        first.GetClientSideObject().Modified()
        first.SMProxy.MarkModified(first.SMProxy)
        last.UpdatePipeline()

    figures = timed(update, repeat)
    summary = cycles_summary(last)
    for proxy in proxies:
        pvs.Delete(proxy)
    return figures, summary


def separate(reader, repeat):
    frame = pvs.CurvatureFrame(Input=reader)
    frame.UpdatePipeline()
    weights = pvs.CurvatureEdgeWeights(Input=frame)
    weights.Weights = "Nearer"
    weights.UpdatePipeline()
    cycles = pvs.FundamentalCycles(Input=weights)
    cycles.BasisMethod = "Shortest"
    return rerun_timed(frame, cycles, (cycles, weights, frame), repeat)


def all_steps(reader, repeat, smoothing):
    cycles = pvs.CurvatureCyclesallsteps(Input=reader)
    cycles.Weighting = "Nearer Angle"
    cycles.SecondSet = "None"
    cycles.BasisMethod = "Shortest"
    cycles.Pair = 0
    cycles.FieldSmoothing = smoothing
    return rerun_timed(cycles, cycles, (cycles,), repeat)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--optimal", action="store_true",
                        help="also time the all-in-one filter with Globally Optimal")
    parser.add_argument("mesh")
    args = parser.parse_args()
    pvs.LoadPlugin(args.plugin, remote=False)
    reader = pvs.OpenDataFile(args.mesh)
    reader.UpdatePipeline()
    faces = reader.GetDataInformation().GetNumberOfCells()
    print("%s: %d faces, load average %.1f %.1f %.1f" % ((os.path.basename(args.mesh), faces)
                                                        + os.getloadavg()))
    rows = [("separate filters", separate(reader, args.repeat)),
            ("all steps", all_steps(reader, args.repeat, "Laplacian"))]
    if args.optimal:
        rows.append(("all steps, Globally Optimal",
                     all_steps(reader, args.repeat, "Globally Optimal")))
    print("| run | wall s | CPU s | cycles | total length |")
    print("|---|---:|---:|---:|---:|")
    for name, ((wall, cpu), (count, total)) in rows:
        print("| %s | %.3f | %.3f | %d | %.10g |" % (name, wall, cpu, count, total))
    print("load average after: %.1f %.1f %.1f" % os.getloadavg())
    (_, (_, (n1, t1))), (_, (_, (n2, t2))) = rows[0], rows[1]
    if n1 != n2 or abs(t1 - t2) > 1e-9 * max(t1, 1.0):
        print("FAILED: the separate filters and the all-in-one filter differ")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
