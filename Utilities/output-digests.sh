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
# torus.off touching at one point (non-manifold until --split-non-manifold), both made by
# Testing/Meshes/mesh_makers.py.
set -u
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="$(realpath "${1:-$here/build/bin/curvature-cycles}")"
data="$here/Testing/Data"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

/usr/bin/python3 - "$here" "$work" <<'EOF'
import os, sys
here, work = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(here, "Testing", "Meshes"))
from mesh_makers import write_bowtie, write_seam_torus
# A grid torus (R 2, r 0.7, 40 x 20 quads as triangles) with an unmerged seam.
write_seam_torus(os.path.join(work, "seam-torus.off"), 40, 20)
# Two tori touching at one point (a bowtie vertex), as in Testing/Python/TestCommandLine.py.
write_bowtie(os.path.join(here, "Testing", "Data", "torus.off"), os.path.join(work, "bowtie.off"))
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
