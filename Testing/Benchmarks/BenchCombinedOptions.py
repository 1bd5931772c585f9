"""The combined selection's options in the all-in-one filter (vtkCurvatureCycles, BasisMethod
COMBINED, Weighting NEARER_ANGLE, no second set: what `curvature-cycles --curvature` runs):
the cost and the result of RootsPerCycle and AngleWeight, as a VTK Python user runs them.

For each mesh and each value (the others at their defaults) the filter runs once on the
surface already read, after one warm-up run with the defaults; printed: wall and CPU seconds
(time.process_time: every thread of the process), the number of cycles, their total length
and the guard's choice per component (field data CurvatureSelection: 0 the greedy's set,
1 the nearer-metric basis, 2 the Euclidean basis). The load average is printed before and
after: on a shared machine compare CPU seconds.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \
        Testing/Benchmarks/BenchCombinedOptions.py MESH.off [MESH.off ...] \
        [--roots 4,8,16,32] [--angle-weights 0,1,4]
"""

import argparse
import os
import time

from curvaturecycles import vtkCurvatureCycles, vtkOFFReader


def run(surface, **options):
    f = vtkCurvatureCycles()
    f.SetInputData(surface)
    f.SetWeightingToNearerAngle()
    f.SetSecondSetToNone()
    f.SetBasisMethodToCombined()
    for name, value in options.items():
        getattr(f, "Set" + name)(value)
    wall, cpu = time.perf_counter(), time.process_time()
    f.Update()
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    cycles = f.GetOutput(0)
    length = cycles.GetCellData().GetArray("Length")
    choice = cycles.GetFieldData().GetArray("CurvatureSelection")
    total = sum(length.GetValue(i) for i in range(cycles.GetNumberOfCells())) if length else 0.0
    choices = [choice.GetValue(i) for i in range(choice.GetNumberOfTuples())] if choice else []
    return wall, cpu, cycles.GetNumberOfCells(), total, choices


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("meshes", nargs="+")
    parser.add_argument("--roots", default="4,8,16,32")
    parser.add_argument("--angle-weights", default="0,1,4")
    args = parser.parse_args()
    print("load average before: %.1f %.1f %.1f" % os.getloadavg())
    print("| mesh | faces | option | wall s | CPU s | cycles | total length | choice |")
    print("|---|---:|---|---:|---:|---:|---:|---|")
    for path in args.meshes:
        reader = vtkOFFReader()
        reader.SetFileName(path)
        reader.Update()
        surface = reader.GetOutput()
        run(surface)  # warm-up: page in the libraries and the allocator's arenas
        settings = [("RootsPerCycle", int(v)) for v in args.roots.split(",")]
        settings += [("AngleWeight", float(v)) for v in args.angle_weights.split(",")]
        for name, value in settings:
            wall, cpu, count, total, choices = run(surface, **{name: value})
            print("| %s | %d | %s %g | %.2f | %.2f | %d | %.6f | %s |"
                  % (os.path.basename(path), surface.GetNumberOfPolys(), name, value, wall, cpu,
                     count, total, choices))
    print("load average after: %.1f %.1f %.1f" % os.getloadavg())


if __name__ == "__main__":
    main()
