#!/usr/bin/env bash
# The md5 of what curvature-cycles writes, over the bundled meshes and the main options, so
# that a refactoring can be shown to leave every result bit-identical (issue 15):
#
#     bash Utilities/output-digests.sh [CLI] > after.txt && diff before.txt after.txt
#
# CLI defaults to build/bin/curvature-cycles. One line per run:
#     <mesh> <options> | rc <exit status> json <md5> vtp <md5> [edges <md5>]
# - json: the md5 of stdout of `--json` with the timing lines removed, i.e. without the two
#   lines that start with `  "seconds": ` and `  "performance": `; everything else of the
#   JSON, "problems" (the warnings) included, is digested byte for byte (the CLI runs in the
#   mesh's folder, so "input" is the bare file name);
# - vtp: the md5 of the file written by `-o` ("none" when no file was written);
# - edges: the md5 of the `--edges` file, for the runs that ask for it.
# Besides Testing/Data, two meshes are generated here (deterministically) so that the repair
# options have something to repair: seam-torus.off, a grid torus whose seam points are
# duplicated (bounded until --merge-points glues them), and bowtie.off, two copies of
# torus.off touching at one point (non-manifold until --split-non-manifold).
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="$(realpath "${1:-$here/build/bin/curvature-cycles}")"
data="$here/Testing/Data"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

/usr/bin/python3 - "$data" "$work" <<'EOF'
import math, os, sys
data, work = sys.argv[1], sys.argv[2]
# A grid torus (R 2, r 0.7, 40 x 20 quads as triangles) whose u = 0 and u = 2 pi columns are
# separate points: coincident up to rounding, an unmerged seam.
nu, nv = 40, 20
pts, tris = [], []
for i in range(nu + 1):
    u = 2 * math.pi * i / nu
    for j in range(nv):
        v = 2 * math.pi * j / nv
        pts.append(((2 + 0.7 * math.cos(v)) * math.cos(u), (2 + 0.7 * math.cos(v)) * math.sin(u), 0.7 * math.sin(v)))
for i in range(nu):
    for j in range(nv):
        a, b = i * nv + j, i * nv + (j + 1) % nv
        c, d = (i + 1) * nv + j, (i + 1) * nv + (j + 1) % nv
        tris += [(a, c, d), (a, d, b)]
with open(os.path.join(work, "seam-torus.off"), "w") as f:
    f.write("OFF\n%d %d 0\n" % (len(pts), len(tris)))
    f.writelines("%.17g %.17g %.17g\n" % p for p in pts)
    f.writelines("3 %d %d %d\n" % t for t in tris)
# Two tori touching at one point (a bowtie vertex), as in Testing/Python/TestCommandLine.py.
with open(os.path.join(data, "torus.off")) as f:
    lines = [l for l in f.read().splitlines() if l and not l.startswith("#")]
nv, nf, _ = map(int, lines[1].split())
verts, faces = lines[2:2 + nv], lines[2 + nv:2 + nv + nf]
xs = [float(v.split()[0]) for v in verts]
right = max(range(nv), key=lambda i: xs[i])
shift = 2 * xs[right]
verts2 = ["%r %s %s" % (shift - float(v.split()[0]), v.split()[1], v.split()[2]) for v in verts]
mirror = {i: (right if i == right else nv + i) for i in range(nv)}
faces2 = ["3 " + " ".join(str(mirror[int(k)]) for k in reversed(fl.split()[1:])) for fl in faces]
with open(os.path.join(work, "bowtie.off"), "w") as f:
    f.write("OFF\n%d %d 0\n%s\n%s\n" % (2 * nv, 2 * nf, "\n".join(verts + verts2), "\n".join(faces + faces2)))
EOF

bundled="torus.off genus3.off eight.obj bounded.ply sphere.stl quads.vtp multi.vtp"
# Options run on every bundled mesh.
common=(
  ""
  "--tree bfs"
  "--tree spt"
  "--weights uniform"
  "--weights min"
  "--weights max"
  "--weights min --estimator covariance"
  "--weights max --smoothing 0"
  "--merge"
  "--pair"
  "--weights min --partners shortest"
  "--length hops"
  "--length weighted --weights min"
  "--selection paper"
  "--no-tighten"
  "--no-wider-tightening"
  "--tolerance 0"
  "--weights min --tree spt --epsilon 0.5"
  "--root 5"
  "--merge-points"
  "--split-non-manifold"
  "--edges"
  "--basis shortest"
  "--merge --basis shortest"
  "--weights min --basis shortest --basis-tolerance 0.0625"
  "--curvature"
  "--loops handle-tunnel"
)
# Options where they mean something: boundaries, seams, non-manifold points.
special=(
  "bounded.ply|--boundary-generators"
  "bounded.ply|--boundary-generators --pair"
  "multi.vtp|--boundary-generators"
  "seam-torus.off|"
  "seam-torus.off|--merge-points"
  "seam-torus.off|--merge-points 0"
  "seam-torus.off|--merge-points --pair"
  "seam-torus.off|--merge-points --merge"
  "seam-torus.off|--merge-points --edges"
  "bowtie.off|"
  "bowtie.off|--split-non-manifold"
  "bowtie.off|--split-non-manifold --pair"
  "bowtie.off|--split-non-manifold --weights min --partners shortest"
  "bowtie.off|--split-non-manifold --edges"
)

digest() { # digest FILE -> md5 or "none"
  if [ -s "$1" ]; then md5sum < "$1" | cut -d' ' -f1; else echo none; fi
}

run() { # run MESHPATH LABEL OPTIONS...
  local mesh="$1" label="$2"
  shift 2
  local args=() edges=""
  for a in "$@"; do
    if [ "$a" = "--edges" ]; then
      edges="$work/edges.vtp"
      args+=(--edges "$edges")
    else
      args+=("$a")
    fi
  done
  rm -f "$work/out.vtp" "$work/edges.vtp"
  # From the mesh's folder, so that "input" in the JSON is the bare file name.
  (cd "$(dirname "$mesh")" && "$cli" "$(basename "$mesh")" -o "$work/out.vtp" --json "${args[@]}") \
    > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  grep -v -e '^  "seconds": ' -e '^  "performance": ' "$work/stdout" > "$work/json"
  local line="$label $* | rc $rc json $(digest "$work/json") vtp $(digest "$work/out.vtp")"
  [ -n "$edges" ] && line="$line edges $(digest "$edges")"
  echo "$line"
}

for mesh in $bundled; do
  for opts in "${common[@]}"; do
    # shellcheck disable=SC2086 # the options are words
    run "$data/$mesh" "$mesh" $opts
  done
done
for case in "${special[@]}"; do
  mesh="${case%%|*}"
  opts="${case#*|}"
  path="$work/$mesh"
  [ -e "$path" ] || path="$data/$mesh"
  # shellcheck disable=SC2086
  run "$path" "$mesh" $opts
done
