#!/usr/bin/env bash
# The ParaView GUI, started under Xvfb with PV_PLUGIN_PATH at the plugin folder, loads the
# plugin by itself and offers its five proxies (what Plugin/README.md tells users to do).
#
#   TestGuiLoad.sh <plugins folder> <work folder>
set -euo pipefail
plugins="$1"
work="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
mkdir -p "${work}"
found="${work}/proxies.txt"
rm -f "${found}"
cat > "${work}/list_proxies.py" << PY
import paraview.simple as simple
names = ["OFFReader", "CurvatureFrame", "CurvatureEdgeWeights", "FundamentalCycles",
         "CyclePairing"]
with open("${found}", "w") as f:
    f.write(" ".join(n for n in names if hasattr(simple, n)))
PY
PV_PLUGIN_PATH="${plugins}" XDG_RUNTIME_DIR="${work}" \
  bash "${here}/run-under-xvfb.sh" \
  bash "${here}/../pvpython.sh" --exe paraview --script="${work}/list_proxies.py" --exit
expected="OFFReader CurvatureFrame CurvatureEdgeWeights FundamentalCycles CyclePairing"
got="$(cat "${found}" 2> /dev/null || echo "(the GUI ran no script)")"
if [ "${got}" != "${expected}" ]; then
  echo "TestGuiLoad: the GUI offers '${got}', expected '${expected}'" >&2
  exit 1
fi
echo "TestGuiLoad: the GUI loaded the plugin from PV_PLUGIN_PATH: ${got}"
