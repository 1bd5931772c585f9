#!/usr/bin/env bash
# Run the private ParaView 5.11 made by Plugin/setup-paraview.sh.
#
#   Plugin/pvpython.sh [args...]             pvpython args...
#   Plugin/pvpython.sh --pvbatch [args...]   pvbatch args...
#   Plugin/pvpython.sh --exe NAME [args...]  any program of the prefix (paraview, pvserver)
#
# pvpython and pvbatch get --force-offscreen-rendering when DISPLAY is empty (enough for
# pipelines; pictures need an X server, e.g. xvfb-run, since Debian's ParaView renders
# through GLX). With a display the flag is left out: under Xvfb it made about one run in
# three abort with "bad X server connection".
#
# Why a wrapper: the unpacked prefix is not known to the dynamic linker. Without
# LD_LIBRARY_PATH pointing at it, pvpython resolves some libraries and Python modules from the
# system VTK 9.1 (python3-vtk9) and crashes with SIGSEGV. The prefix's own Python packages
# (paraview, vtkmodules of VTK 9.2) are put first on PYTHONPATH so that the system VTK 9.1
# package can never shadow them.
#
# Environment:
#   CURVATURECYCLES_CACHE            cache folder (default: ~/.cache/curvaturecycles)
#   CURVATURECYCLES_PARAVIEW_PREFIX  prefix (default: $CURVATURECYCLES_CACHE/paraview-prefix)
set -euo pipefail

cache="${CURVATURECYCLES_CACHE:-${HOME}/.cache/curvaturecycles}"
prefix="${CURVATURECYCLES_PARAVIEW_PREFIX:-${cache}/paraview-prefix}"

exe=pvpython
offscreen=()
[ -n "${DISPLAY:-}" ] || offscreen=(--force-offscreen-rendering)
case "${1:-}" in
  --pvbatch)
    exe=pvbatch
    shift
    ;;
  --exe)
    exe="${2:?--exe needs a program name}"
    offscreen=()
    shift 2
    ;;
esac

program="${prefix}/usr/bin/${exe}"
if [ ! -x "${program}" ]; then
  echo "pvpython.sh: ${program} not found; run Plugin/setup-paraview.sh first" >&2
  exit 1
fi

export LD_LIBRARY_PATH="${prefix}/usr/lib/x86_64-linux-gnu${LD_LIBRARY_PATH:+:${LD_LIBRARY_PATH}}"
export PYTHONPATH="${prefix}/usr/lib/python3/dist-packages${PYTHONPATH:+:${PYTHONPATH}}"
exec "${program}" "${offscreen[@]}" "$@"
