#!/usr/bin/env bash
# Runs the example Examples/ParaView/paper_figures.py as a user would (under xvfb-run) and
# checks the figures it writes (CheckPaperFigures.py): each exists, is a row of panels of the
# requested size, and no panel is blank or shows the grey surface alone.
#
#   TestPaperFigures.sh <CurvatureCycles.so> <Testing/Data> <output folder>
set -euo pipefail
plugin="$1"
data="$2"
out="$3"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source_dir="$(cd "${here}/../.." && pwd)"
rm -rf "${out}"
mkdir -p "${out}"

run() {
  # xvfb-run -a searches from display 99 up like every other xvfb-run on the machine; two
  # starting together can take the same display, and ParaView then aborts with "bad X server
  # connection". Start elsewhere, and retry once when that happened.
  set +e
  XDG_RUNTIME_DIR="${out}" xvfb-run -n $((200 + RANDOM % 700)) -a -s "-screen 0 1024x768x24" \
    bash "${source_dir}/Plugin/pvpython.sh" "${source_dir}/Examples/ParaView/paper_figures.py" \
    --plugin "${plugin}" --data "${data}" --output "${out}" --panel 600 450 >"${out}/log" 2>&1
  local status=$?
  set -e
  cat "${out}/log"
  return "${status}"
}

if ! run; then
  grep -q "bad X server connection" "${out}/log" || exit 1
  echo "TestPaperFigures: the X display was lost (another xvfb-run?): one retry"
  run
fi
bash "${source_dir}/Plugin/pvpython.sh" "${here}/CheckPaperFigures.py" "${out}" 600 450
