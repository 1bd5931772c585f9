#!/usr/bin/env bash
# Runs the example Examples/ParaView/cycles_picture.py as a user would (under xvfb-run) and
# checks the picture it writes (CheckCyclesPicture.py).
#
#   TestCyclesPicture.sh <CurvatureCycles.so> <surface> <pairs> <png>
set -euo pipefail
plugin="$1"
surface="$2"
pairs="$3"
png="$4"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source_dir="$(cd "${here}/../.." && pwd)"
mkdir -p "$(dirname "${png}")"
rm -f "${png}"
XDG_RUNTIME_DIR="$(dirname "${png}")" bash "${here}/run-under-xvfb.sh" \
  bash "${source_dir}/Plugin/pvpython.sh" "${source_dir}/Examples/ParaView/cycles_picture.py" \
  --plugin "${plugin}" --size 800 450 "${surface}" "${png}"
bash "${source_dir}/Plugin/pvpython.sh" "${here}/CheckCyclesPicture.py" "${png}" 800 450 "${pairs}"
