#!/usr/bin/env bash
# Run a command under a fresh Xvfb (xvfb-run), retrying only when the client could not
# reach the X server.
#
#   run-under-xvfb.sh COMMAND [ARGS...]
#
# Measured on the shared CI machine: about one run in four of pvpython/paraview under
# xvfb-run aborted with "vtkXOpenGLRenderWindow: bad X server connection" while the Xvfb
# server was alive before and after (checked with xdpyinfo); the same command passed on the
# next try. That is the machine, not the plugin, so such runs are retried (3 tries); any
# other failure is returned at once. xvfb-run -a takes the first free display from -n on;
# a random start keeps concurrent runs of other tests off each other's displays.
set -uo pipefail
log="$(mktemp)"
trap 'rm -f "${log}"' EXIT
for attempt in 1 2 3; do
  display=$((100 + RANDOM % 800))
  xvfb-run -a -n "${display}" -s "-screen 0 1024x768x24" "$@" > "${log}" 2>&1
  status=$?
  cat "${log}"
  if [ "${status}" -eq 0 ] || ! grep -q "bad X server connection" "${log}"; then
    exit "${status}"
  fi
  echo "run-under-xvfb: try ${attempt}: the client could not reach Xvfb; retrying" >&2
done
exit "${status}"
