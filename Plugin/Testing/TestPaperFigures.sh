#!/usr/bin/env bash
# Runs the example Examples/ParaView/paper_figures.py as a user would (under xvfb-run, through
# run-under-xvfb.sh, which retries when the client cannot reach Xvfb) and checks the figures
# it writes (CheckPaperFigures.py): each exists, is a row of 400x300 panels (the README's size,
# and that of the baselines of CompareBaselineImages.py), and no panel is blank or shows the
# grey surface alone.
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
XDG_RUNTIME_DIR="${out}" bash "${here}/run-under-xvfb.sh" \
  bash "${source_dir}/Plugin/pvpython.sh" "${source_dir}/Examples/ParaView/paper_figures.py" \
  --plugin "${plugin}" --data "${data}" --output "${out}" --panel 400 300
bash "${source_dir}/Plugin/pvpython.sh" "${here}/CheckPaperFigures.py" "${out}" 400 300
