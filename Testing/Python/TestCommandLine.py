"""curvature-cycles as a user runs it: every bundled format, --json, --edges, options,
and bad input (missing file, malformed OFF, unknown option, a non-orientable component)."""
import json
import os
import sys

from checker import Checker
from cli_run import DATA, TMP
from cli_run import run as cli_run
from mesh_makers import (write_band_and_torus, write_book, write_bowtie, write_moebius_band,
                         write_seam_torus)

check = Checker("TestCommandLine.py")


def run(*args):
    return cli_run(*args, timeout=120)


EXPECTED = {"torus.off": [1], "genus3.off": [3], "eight.obj": [2], "bounded.ply": [1],
            "sphere.stl": [0], "quads.vtp": [1], "multi.vtp": [1, 0, 2]}
for name, genus in EXPECTED.items():
    out = os.path.join(TMP, name + ".cycles.vtp")
    rc, stdout, stderr = run(os.path.join(DATA, name), "-o", out, "--json")
    check(rc == 0 and stderr == "", "%s: exit 0 and quiet stderr (rc %d, %r)" % (name, rc, stderr))
    report = json.loads(stdout)
    check([c["genus"] for c in report["components"]] == genus, name + ": genus per component")
    check(len(report["cycles"]) == 2 * sum(genus), name + ": 2g cycles")
    check(all(c["edges"] >= 3 and c["length"] > 0 for c in report["cycles"]), name + ": cycle sizes")
    check(os.path.getsize(out) > 0, name + ": output written")

# Text report, decomposition output, and every tree / selection option.
edges = os.path.join(TMP, "edges.vtp")
rc, stdout, _ = run(os.path.join(DATA, "genus3.off"), "-o", os.path.join(TMP, "g3.vtp"), "--edges", edges)
check(rc == 0 and "genus 3" in stdout and "6 cycles" in stdout and os.path.exists(edges), "text report")
gens = {}
for tree in ("mst", "bfs", "spt"):
    for sel in ("matroid", "paper"):
        rc, stdout, _ = run(os.path.join(DATA, "eight.obj"), "-o", os.path.join(TMP, "e.vtp"), "--json",
                            "--tree", tree, "--selection", sel, "--length", "hops")
        cycles = json.loads(stdout)["cycles"]
        check(rc == 0 and len(cycles) == 4, "eight.obj --tree %s --selection %s" % (tree, sel))
        gens[(tree, sel)] = sorted(tuple(c["generator_edge"]) for c in cycles)
    check(gens[(tree, "matroid")] == gens[(tree, "paper")], "matroid == paper selection, tree " + tree)
rc, stdout, _ = run(os.path.join(DATA, "bounded.ply"), "-o", os.path.join(TMP, "b.vtp"), "--json", "--boundary-generators")
check(rc == 0 and len(json.loads(stdout)["cycles"]) == 3, "bounded: 2g + b - 1 = 3 with --boundary-generators")
rc, stdout, _ = run(os.path.join(DATA, "torus.off"), "-o", os.path.join(TMP, "t.vtp"), "--json", "--no-tighten")
raw = sum(c["length"] for c in json.loads(stdout)["cycles"])
rc, stdout, _ = run(os.path.join(DATA, "torus.off"), "-o", os.path.join(TMP, "t.vtp"), "--json")
check(sum(c["length"] for c in json.loads(stdout)["cycles"]) <= raw + 1e-9, "tightening never lengthens")

# Bad input: non-zero exit and a one-line reason.
bad_off = os.path.join(TMP, "truncated.off")
with open(bad_off, "w") as f:
    f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n")
unknown = os.path.join(TMP, "points.xyz")
with open(unknown, "w") as f:
    f.write("0 0 0\n")
for args, reason in (((os.path.join(TMP, "missing.off"),), "cannot open"),
                     ((bad_off,), "file ends after 2 of 3 vertices"),
                     ((os.path.join(DATA, "torus.off"), "--bogus"), "unknown option"),
                     ((os.path.join(DATA, "torus.off"), "--tree", "dfs"), "bad value"),
                     ((unknown,), "unknown file type")):
    rc, stdout, stderr = run(*args)
    check(rc == 1 and len(stderr.strip().splitlines()) == 1 and reason in stderr,
          "%s: exit 1 with one line naming '%s' (rc %d, %r)" % (args, reason, rc, stderr))

# A Moebius band next to a torus: the band is reported, the torus still processed, exit 3.
band = os.path.join(TMP, "band_and_torus.off")
write_band_and_torus(os.path.join(DATA, "torus.off"), band)
rc, stdout, stderr = run(band, "-o", os.path.join(TMP, "bt.vtp"), "--json")
report = json.loads(stdout)
check(rc == 3, "partial result exits 3 (got %d)" % rc)
check("non-orientable" in stderr, "the band is named non-orientable on stderr")
check([c["valid"] for c in report["components"]] == [True, False] and len(report["cycles"]) == 2,
      "torus cycles kept, band skipped")

# Truncated or malformed files of every format: exit 1 and one line, never a crash (VTK's
# PLY reader crashes on these, so the command line checks PLY and STL files first).
def truncated(name, size, suffix):
    path = os.path.join(TMP, "truncated-" + name)
    with open(os.path.join(DATA, name), "rb") as f, open(path, "wb") as g:
        g.write(f.read()[:size] + suffix)
    return path


for path, reason in ((truncated("bounded.ply", 300000, b""), "PLY file ends"),
                     (truncated("sphere.stl", 50000, b""), "binary STL announces 3608 triangles"),
                     (truncated("genus3.off", 400000, b""), "file ends after"),
                     (truncated("multi.vtp", 100000, b""), "rror"),
                     (truncated("eight.obj", 1000, b"\nf 1 x 2\n"), "Error reading 'v'")):
    rc, stdout, stderr = run(path, "-o", os.path.join(TMP, "x.vtp"))
    check(rc == 1 and len(stderr.strip().splitlines()) == 1 and reason in stderr,
          "%s: exit 1 with one line naming '%s' (rc %d, %r)" % (os.path.basename(path), reason, rc, stderr[:300]))

# The module's OBJ and PLY readers (vtkSurfaceOBJReader, vtkSurfacePLYReader) name the line.
with open(os.path.join(DATA, "eight.obj"), "rb") as f:
    obj = f.read()
with open(os.path.join(DATA, "bounded.ply"), "rb") as f:
    ply = f.read()
for name, data, reason in (("bad-face.obj", obj[:obj.rfind(b"\n", 0, 1000) + 1] + b"f 1 x 2\n",
                            ":17: Error reading 'f'"),
                           ("bad-index.obj", obj + b"f 1 2 99999\n", "vertex index 99999 is beyond"),
                           ("cut-faces.ply", ply[:596000], "PLY file ends in face")):
    path = os.path.join(TMP, name)
    with open(path, "wb") as g:
        g.write(data)
    rc, stdout, stderr = run(path, "-o", os.path.join(TMP, "x.vtp"))
    check(rc == 1 and len(stderr.strip().splitlines()) == 1 and reason in stderr,
          "%s: exit 1 with one line naming '%s' (rc %d, %r)" % (name, reason, rc, stderr[:300]))

# Curvature weights, pairing and merging (Sec. 5 and 4) from the command line.
for w in ("min", "max"):
    rc, stdout, _ = run(os.path.join(DATA, "eight.obj"), "-o", os.path.join(TMP, "w.vtp"), "--json", "--weights", w)
    check(rc == 0 and len(json.loads(stdout)["cycles"]) == 4, "--weights " + w)
rc, stdout, _ = run(os.path.join(DATA, "genus3.off"), "-o", os.path.join(TMP, "p.vtp"), "--json", "--pair")
report = json.loads(stdout)
matrix = report["intersection_matrix"]
check(rc == 0 and len(matrix) == 6 and all(matrix[i][j] == -matrix[j][i] for i in range(6) for j in range(6)),
      "--pair: antisymmetric 6 x 6 intersection matrix")
check(all(abs(matrix[c["id"]][c["paired_cycle"]]) == 1 for c in report["cycles"]), "--pair: partners cross once")
rc, stdout, _ = run(os.path.join(DATA, "eight.obj"), "-o", os.path.join(TMP, "m.vtp"), "--json", "--merge")
report = json.loads(stdout)
check(rc == 0 and report["merged"] and sorted(c["source_set"] for c in report["cycles"]) == [0, 0, 1, 1],
      "--merge: two min and two max cycles merged")
# --partners shortest: the min set merged with the shortest-path set; on torus.off the result
# is a parallel (8.18 long, from the min set) and a meridian (4.4) instead of the min set's
# long staircase partner.
rc, stdout, _ = run(os.path.join(DATA, "torus.off"), "-o", os.path.join(TMP, "s.vtp"), "--json",
                    "--weights", "min", "--partners", "shortest")
report = json.loads(stdout)
total = sum(c["length"] for c in report["cycles"])
check(rc == 0 and report["merged"] and report["merged_sets"] == ["min", "shortest-path"] and
      sorted(c["source_set"] for c in report["cycles"]) == [0, 1] and total < 13.5,
      "--partners shortest: one min and one shortest-path cycle, %.2f long in all" % total)
rc, _, stderr = run(os.path.join(DATA, "torus.off"), "--partners", "shortest")
check(rc == 1 and "--partners needs --weights min or max" in stderr, "--partners needs min|max weights")

# Repairs from the command line: a bowtie of two tori sharing one point is split.
bowtie = os.path.join(TMP, "bowtie.off")
write_bowtie(os.path.join(DATA, "torus.off"), bowtie)
rc, stdout, stderr = run(bowtie, "-o", os.path.join(TMP, "bow.vtp"), "--json")
check(rc == 1 and "non-manifold vertices" in stderr, "bowtie refused (rc %d)" % rc)
rc, stdout, stderr = run(bowtie, "-o", os.path.join(TMP, "bow.vtp"), "--json", "--split-non-manifold")
report = json.loads(stdout) if stdout else {"components": [], "cycles": [], "repairs": []}
check(rc == 0 and [c["genus"] for c in report["components"]] == [1, 1] and len(report["cycles"]) == 4
      and any("split 1 non-manifold points" in r for r in report["repairs"]), "bowtie split: two tori")

# Pairing and merging on repaired surfaces (issue 15): an unmerged seam glued, the bowtie split.
seam = os.path.join(TMP, "seam.off")
write_seam_torus(seam, 24, 12)
for mesh, args, pairs in ((seam, ["--merge-points", "--pair"], 1),
                          (seam, ["--merge-points", "--merge"], 1),
                          (bowtie, ["--split-non-manifold", "--pair"], 2),
                          (bowtie, ["--split-non-manifold", "--weights", "min", "--partners", "shortest"], 2)):
    rc, stdout, stderr = run(mesh, "-o", os.path.join(TMP, "rep.vtp"), "--json", *args)
    report = json.loads(stdout) if stdout.strip() else {"cycles": []}
    cycles = report["cycles"]
    check(rc == 0 and len(cycles) == 2 * pairs and report.get("repairs") and
          sorted(c["pair"] for c in cycles) == sorted(list(range(pairs)) * 2) and
          all(abs(report["intersection_matrix"][c["id"]][c["paired_cycle"]]) == 1 for c in cycles),
          "%s %s: %d pairs on the repaired surface (rc %d, %r)"
          % (os.path.basename(mesh), " ".join(args), pairs, rc, stderr[:200]))

# Issue 14, CLI honesty. Each block failed before the fix.
def run_in(cwd, *args):
    return cli_run(*args, timeout=120, cwd=cwd)


torus = os.path.join(DATA, "torus.off")
# A write failure is exit 1 with one line naming the path and why (it was "wrote ...", exit 3).
for target, why in ((os.path.join(TMP, "no-such-dir", "x.vtp"), "no such directory"),
                    (TMP, "is a directory"),
                    (os.path.join(TMP, "x.obj"), "format follows the extension")):
    rc, stdout, stderr = run(torus, "-o", target)
    check(rc == 1 and stderr.count("\n") == 1 and target in stderr and why in stderr and
          "wrote" not in stdout, "-o %s: exit 1, one line naming it and '%s' (rc %d, %r)"
          % (target, why, rc, stderr))
check(not os.path.exists(os.path.join(TMP, "x.obj")), "-o x.obj writes nothing")
# The format follows the extension: .vtk is VTK's legacy format, .vtp XML.
for ext, head in (("vtk", b"# vtk DataFile"), ("vtp", b"<?xml")):
    out = os.path.join(TMP, "format." + ext)
    rc, _, _ = run(torus, "-o", out, "--edges", os.path.join(TMP, "format-edges." + ext))
    with open(out, "rb") as f:
        first = f.read(64)
    check(rc == 0 and (first.startswith(head) or (ext == "vtp" and b"<VTKFile" in first)),
          "-o *.%s writes the %s format (%r)" % (ext, ext, first[:20]))
# --json always prints one JSON object, with "error" when the run fails.
for args, words in (((os.path.join(TMP, "missing.off"), "--json"), "cannot open"),
                    ((torus, "--json", "--bogus"), "unknown option"),
                    ((bowtie, "--json", "-o", os.path.join(TMP, "b.vtp")), "non-manifold"),
                    ((torus, "--json", "-o", TMP), "is a directory")):
    rc, stdout, stderr = run(*args)
    try:
        report = json.loads(stdout)
    except ValueError:
        report = {}
    check(rc == 1 and words in report.get("error", ""),
          "%s: a JSON object with the error (rc %d, stdout %r)" % (" ".join(args[1:]), rc, stdout[:200]))
# --version.
rc, stdout, _ = run("--version")
check(rc == 0 and stdout.startswith("curvature-cycles ") and stdout.strip().split()[1][0].isdigit(),
      "--version prints the version (%r)" % stdout)
# Messages name the command line's flags, not the filters' properties.
rc, _, stderr = run(seam, "-o", os.path.join(TMP, "s.vtp"))
check(rc == 0 and "--merge-points glues them" in stderr and "MergeDuplicatePoints" not in stderr and
      "MergeTolerance" not in stderr, "seam: the hint names --merge-points (%r)" % stderr)
rc, _, stderr = run(bowtie, "-o", os.path.join(TMP, "b.vtp"))
check(rc == 1 and "--split-non-manifold may repair" in stderr and "SplitNonManifold" not in stderr,
      "bowtie: the hint names --split-non-manifold (%r)" % stderr)
# Hints only where they help. The circle: coincident points whose gluing makes the surface
# non-manifold (three pages of a book, each with its own spine points) were called an
# unmerged seam with the --merge-points hint; merged, the error hinted --split-non-manifold;
# split, the seam warning came back.
book = os.path.join(TMP, "book.off")
write_book(book)
rc, _, stderr = run(book, "-o", os.path.join(TMP, "book.vtp"))
check(rc == 0 and "coincide" in stderr and "would not repair" in stderr and
      "glues them" not in stderr and "MergeDuplicatePoints" not in stderr,
      "book as read: coincident points reported, no merge hint (%r)" % stderr)
# Split alone (the step that brought the seam hint back): gluing then splitting changes
# nothing, so nothing is suggested.
rc, _, stderr = run(book, "-o", os.path.join(TMP, "book.vtp"), "--split-non-manifold")
check(rc == 0 and "glues them" not in stderr and "MergeDuplicatePoints" not in stderr,
      "book --split-non-manifold: no merge hint (%r)" % stderr)
rc, _, stderr = run(book, "-o", os.path.join(TMP, "book.vtp"), "--merge-points")
check(rc == 1 and "--split-non-manifold may repair" in stderr and "other components" not in stderr,
      "book merged: non-manifold, the split hint, no 'other components' (%r)" % stderr)
rc, _, stderr = run(book, "-o", os.path.join(TMP, "book.vtp"), "--merge-points", "--split-non-manifold")
check(rc == 0 and "coincide" not in stderr, "book merged and split: no seam warning again (%r)" % stderr)
# A Moebius band alone: no split hint (splitting cannot orient it), no 'other components'.
band_alone = os.path.join(TMP, "band.off")
write_moebius_band(band_alone)
rc, _, stderr = run(band_alone, "-o", os.path.join(TMP, "band.vtp"))
check(rc == 1 and "non-orientable" in stderr and "split" not in stderr.lower() and
      "other components" not in stderr,
      "Moebius band: no split hint, no 'other components' (%r)" % stderr)
rc, _, stderr = run(band, "-o", os.path.join(TMP, "bt.vtp"))
check(rc == 3 and "The other components are processed." in stderr and "split" not in stderr.lower(),
      "band next to a torus: the others are processed, no split hint (%r)" % stderr)
# Without -o an existing cycles.vtp is kept, with a warning naming -o and --force (it was
# replaced silently); the run still writes the rest (exit 0); -o or --force replace it.
here = os.path.join(TMP, "default-output")
os.makedirs(here, exist_ok=True)
default = os.path.join(here, "cycles.vtp")
if os.path.exists(default):
    os.remove(default)
rc1, _, _ = run_in(here, torus)
size = os.path.getsize(default) if os.path.exists(default) else -1
with open(default, "ab") as f:
    f.write(b"mark")
rc2, _, stderr2 = run_in(here, torus)
with open(default, "rb") as f:
    kept = f.read().endswith(b"mark")
rc3, _, _ = run_in(here, torus, "--force")
rc4, _, _ = run_in(here, torus, "-o", "cycles.vtp")
check(rc1 == 0 and size > 0 and rc2 == 0 and kept and "was kept" in stderr2 and "-o FILE" in stderr2 and
      "--force" in stderr2 and rc3 == 0 and rc4 == 0 and os.path.getsize(default) == size,
      "without -o: written once, then kept with a warning naming -o and --force, replaced with "
      "--force or -o (rc %d %d %d %d, %r)" % (rc1, rc2, rc3, rc4, stderr2))
# --merge without a mixed basis: says so on stderr with the reason, exit 0, the single set.
rc, stdout, stderr = run(os.path.join(DATA, "bounded.ply"), "-o", os.path.join(TMP, "m.vtp"), "--json",
                         "--merge", "--boundary-generators")
report = json.loads(stdout)
check(rc == 0 and "--merge found no mixed basis of the min and max cycle sets (" in stderr and
      "complementary partner" in stderr and not report["merged"] and len(report["cycles"]) == 3 and
      len({c["source_set"] for c in report["cycles"]}) == 1,
      "--merge without a mixed basis: the reason on stderr, exit 0, one set (rc %d, %r)" % (rc, stderr))
# ... and which set came out (issue 12): JSON merge_fallback_set, the text's merge line.
source = {c["source_set"] for c in report["cycles"]}
check(report.get("merge_fallback_set") == ["min", "max"][source.pop()],
      "--merge fallback names its set in the JSON (%r)" % report.get("merge_fallback_set"))
rc, stdout, _ = run(os.path.join(DATA, "bounded.ply"), "-o", os.path.join(TMP, "m.vtp"), "--force",
                    "--merge", "--boundary-generators")
check(rc == 0 and ("merge: not merged, the output is the min set unchanged" in stdout or
                  "merge: not merged, the output is the max set unchanged" in stdout),
      "--merge fallback names its set in the text report")

# Every stage reported (issue 16): --json lists them in the order they ran, the second set's
# with its suffix, the loop stages after the chain; the stages add up to their total, which
# the whole run (from the start of main) contains; --verbose prints the same stages as text.
STAGES = ["read", "convert", "connectivity", "frame", "smoothing", "weights", "tree", "cograph",
          "lengths", "selection", "extraction", "output"]
SECOND = ["weights", "tree", "cograph", "lengths", "selection", "extraction", "output"]
for args, expected in ((["--weights", "min"], STAGES + ["write"]),
                       (["--pair"], ["read", "convert", "connectivity"] + STAGES[5:] +
                        ["pairing", "write"]),
                       (["--merge"], STAGES + [s + " (second set)" for s in SECOND] +
                        ["merge", "write"]),
                       (["--loops", "handle-tunnel"], ["read", "convert", "connectivity"] +
                        STAGES[5:] + ["loops", "write"])):
    rc, stdout, _ = run(os.path.join(DATA, "eight.obj"), "-o", os.path.join(TMP, "st.vtp"), "--json",
                        *args)
    report = json.loads(stdout)
    perf = report["performance"]
    names = [t["name"] for t in perf["stages"]]
    check(rc == 0 and names == expected, "--json %s: stages %s" % (" ".join(args), names))
    seconds = report["seconds"]
    total = sum(t["seconds"] for t in perf["stages"])
    check(list(seconds) == expected + ["total", "whole"] and
          all(seconds[s] == t["seconds"] for s, t in zip(expected, perf["stages"])) and
          abs(total - seconds["total"]) < 1e-6 and total <= seconds["whole"] + 1e-6 and
          seconds["whole"] == perf["whole_seconds"] and
          all(t["seconds"] >= 0 and t["cpu_seconds"] >= 0 and t["minor_page_faults"] >= 0
              for t in perf["stages"]) and
          abs(sum(t["cpu_seconds"] for t in perf["stages"]) - perf["cpu_seconds"]) < 1e-6 and
          perf["cpu_seconds"] <= perf["whole_cpu_seconds"] + 1e-6 and
          perf["minor_page_faults"] <= perf["whole_minor_page_faults"],
          "--json %s: seconds by stage, their total, the whole run (%r)" % (" ".join(args), perf))
    check(perf["peak_memory_bytes"] > 1 << 20 and perf["parallel"].endswith("threads"),
          "--json %s: peak memory and parallel backend (%r)" % (" ".join(args), perf))
rc, stdout, _ = run(os.path.join(DATA, "eight.obj"), "-o", os.path.join(TMP, "st.vtp"), "--verbose",
                    "--weights", "min")
rows = [line.split()[0] for line in stdout.splitlines() if line.startswith("  ") and
        len(line.split()) == 4 and not line.startswith("  cycle")]
check(rc == 0 and rows == STAGES + ["write", "total", "whole"] and "peak memory" in stdout,
      "--verbose lists every stage, the total, the whole run and the peak memory (%s)" % rows)
rc, stdout, _ = run(os.path.join(DATA, "eight.obj"), "-o", os.path.join(TMP, "st.vtp"))
check(rc == 0 and any(line.startswith("time: read") and "peak memory" in line
                      for line in stdout.splitlines()), "text report: the time line")

sys.exit(check.result())
