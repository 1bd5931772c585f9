# SPDX-License-Identifier: BSD-3-Clause
"""The same input gives byte-identical output, across runs and across thread counts.

DESIGN.md: ties are broken by ids, never by pointer values, hash order or thread timing.
Two checks, each on the genus-3 surface and the 3-component mesh:
 1. the command line (curvature weights, pairing, merging; and the exact shortest basis,
    issue 11, whose searches run in parallel batches of roots) writes the same cycles.vtp,
    edges.vtp and JSON report, byte for byte, in two runs with VTK_SMP_MAX_THREADS=1 and
    two with 2 and 4 (more threads than cores changes the SMP partition);
 2. the whole filter pipeline from Python (vtkCurvatureFrame -> vtkCurvatureEdgeWeights
    -> vtkFundamentalCycles (both ports) -> vtkCyclePairing, two sets merged; and
    vtkFundamentalCycles with BasisMethod Shortest, exact and certified, Euclidean and on
    the min-curvature weights) gives identical points, cells and arrays (point, cell and
    field data, every output port) after vtkSMPTools.Initialize(1), (2) and (4), and when
    repeated. Each thread count runs in a
    child process of its own (this script with --pipeline): TBB keeps the first worker
    limit of a process, so re-initializing in one process would not change the threads.
Run: PYTHONPATH=<build>/lib/python3/dist-packages CURVATURECYCLES_DATA=Testing/Data
     CURVATURECYCLES_CLI=<build>/bin/curvature-cycles CURVATURECYCLES_TMP=/tmp \
     /usr/bin/python3 TestDeterminism.py
"""
import hashlib
import json
import os
import subprocess
import sys

from checker import Checker

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkSMPTools
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from curvaturecycles import vtkCurvatureFrame, vtkFundamentalCycles, vtkOFFReader
from cycle_pipelines import merged, min_max_sets

DATA = os.environ["CURVATURECYCLES_DATA"]
CLI = os.environ["CURVATURECYCLES_CLI"]
TMP = os.path.join(os.environ["CURVATURECYCLES_TMP"], "determinism")
os.makedirs(TMP, exist_ok=True)
INPUTS = ("genus3.off", "multi.vtp")
THREADS = (1, 1, 2, 2, 4)
# Option sets of the command line: the paper's pipeline, and the exact shortest basis.
CLI_OPTIONS = (("paper", ["--weights", "min", "--pair", "--merge"]),
               ("shortest", ["--basis", "shortest", "--basis-tolerance", "0", "--pair"]))
check = Checker("TestDeterminism")


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def cli_outputs(name, threads, run, tag, options):
    """Runs the CLI; returns the digests of cycles.vtp, edges.vtp and stdout."""
    base = os.path.join(TMP, "%s.%s.t%d.r%d" % (name, tag, threads, run))
    env = dict(os.environ, VTK_SMP_MAX_THREADS=str(threads))
    p = subprocess.run([CLI, os.path.join(DATA, name), "-o", base + ".cycles.vtp", "--edges",
                        base + ".edges.vtp", "--json"] + options,
                       env=env, capture_output=True, timeout=600)
    check(p.returncode == 0, "%s: CLI exit 0 with %d threads (rc %d, %s)"
          % (name, threads, p.returncode, p.stderr.decode(errors="replace").strip()))
    # The report names the output files, which differ per run, and its timings and memory:
    # compare the rest.
    report = json.loads(p.stdout.decode().replace(base, "OUT"))
    if tag == "shortest":
        check(report.get("basis_optimal") is True,
              "%s: --basis shortest --basis-tolerance 0 proven optimal with %d threads"
              % (name, threads))
    report.pop("seconds", None)
    report.pop("performance", None)
    return (digest(base + ".cycles.vtp"), digest(base + ".edges.vtp"),
            hashlib.sha256(json.dumps(report, sort_keys=True).encode()).hexdigest())


def read(name):
    path = os.path.join(DATA, name)
    reader = vtkOFFReader() if name.endswith(".off") else vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def fingerprint(data):
    """Every point, cell and array of a vtkPolyData, as bytes (order included)."""
    h = hashlib.sha256()
    if data.GetPoints() is not None:
        h.update(vtk_to_numpy(data.GetPoints().GetData()).tobytes())
    for cells in (data.GetVerts(), data.GetLines(), data.GetPolys(), data.GetStrips()):
        h.update(vtk_to_numpy(cells.GetOffsetsArray()).tobytes())
        h.update(vtk_to_numpy(cells.GetConnectivityArray()).tobytes())
    for attributes in (data.GetPointData(), data.GetCellData(), data.GetFieldData()):
        for i in range(attributes.GetNumberOfArrays()):
            a = attributes.GetAbstractArray(i)
            h.update(str(a.GetName()).encode())
            if a.IsA("vtkStringArray"):
                h.update("\0".join(a.GetValue(k) for k in range(a.GetNumberOfValues())).encode())
            else:
                h.update(vtk_to_numpy(a).tobytes())
    return h.hexdigest()


def pipeline(surface):
    """Fingerprints of every output of the Sec. 3-5 pipeline on one surface."""
    frame = vtkCurvatureFrame()
    frame.SetInputData(surface)
    sets = min_max_sets(frame.GetOutputPort())
    weight_ports = [s.GetInputConnection(0, 0) for s in sets]
    merge = merged(surface, sets)
    outputs = [frame.GetOutput()] + [s.GetOutput(p) for s in sets for p in (0, 1)]
    outputs += [merge.GetOutput(p) for p in range(merge.GetNumberOfOutputPorts())]
    check(sets[0].GetOutput(0).GetNumberOfCells() > 0, "pipeline produced cycles")
    # The shortest basis (issue 11): its searches run in parallel batches of roots.
    for port, tolerance in ((None, 0.0), (None, 0.05), (weight_ports[0], 0.0)):
        shortest = vtkFundamentalCycles()
        if port is None:
            shortest.SetInputData(surface)
        else:
            shortest.SetInputConnection(port)
        shortest.SetBasisMethodToShortest()
        shortest.SetShortestBasisTolerance(tolerance)
        shortest.Update()
        out = shortest.GetOutput(0)
        optimal = out.GetFieldData().GetArray("BasisOptimal")
        check(out.GetNumberOfCells() > 0 and optimal is not None,
              "shortest basis (tolerance %g) produced cycles and BasisOptimal" % tolerance)
        check(tolerance > 0 or (optimal is not None and optimal.GetTuple1(0) == 1),
              "exact shortest basis proven optimal")
        outputs += [shortest.GetOutput(p) for p in (0, 1)]
    return [fingerprint(o) for o in outputs]


def pipeline_child(name, threads):
    """--pipeline NAME THREADS: prints the pipeline's fingerprints, one line each."""
    vtkSMPTools.Initialize(threads)
    check(vtkSMPTools.GetEstimatedNumberOfThreads() == threads,
          "vtkSMPTools.Initialize(%d) took effect" % threads)
    for f in pipeline(read(name)):
        print(f)
    # stdout is the fingerprints the parent compares: no verdict line here.
    sys.exit(1 if check.failures else 0)


if len(sys.argv) == 4 and sys.argv[1] == "--pipeline":
    pipeline_child(sys.argv[2], int(sys.argv[3]))

for name in INPUTS:
    for tag, options in CLI_OPTIONS:
        results = {}
        for run, threads in enumerate(THREADS):
            results[(threads, run)] = cli_outputs(name, threads, run, tag, options)
        first = results[(THREADS[0], 0)]
        for key, value in results.items():
            for label, a, b in zip(("cycles.vtp", "edges.vtp", "report"), first, value):
                check(a == b, "%s: CLI (%s) %s with %d threads (run %d) differs from 1 thread "
                      "(run 0)" % (name, tag, label, key[0], key[1]))

    reference = None
    for run, threads in enumerate(THREADS):
        p = subprocess.run([sys.executable, __file__, "--pipeline", name, str(threads)],
                           capture_output=True, text=True, timeout=600)
        check(p.returncode == 0, "%s: pipeline with %d threads (rc %d, %s)"
              % (name, threads, p.returncode, p.stdout + p.stderr))
        prints = p.stdout.split()
        reference = reference or prints
        # frame, 2 x (cycles, decomposition), the merged set (vtkCyclePairing's ports) and
        # 3 x the shortest basis (cycles, decomposition)
        check(len(prints) >= 12 and len(prints) == len(reference),
              "%s: every pipeline output fingerprinted (%d)" % (name, len(prints)))
        for port, (a, b) in enumerate(zip(reference, prints)):
            check(a == b, "%s: pipeline output %d with %d threads (run %d) differs from run 0"
                  % (name, port, threads, run))

sys.exit(check.result())
