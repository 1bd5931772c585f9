#!/usr/bin/env bash
# Installs the build tree into a fresh prefix, then builds and runs the standalone example
# against it (find_package(CurvatureCycles)), and imports the installed Python package.
#   build-against-install.sh BUILD_DIR WORK_DIR DATA_DIR
set -euo pipefail
build="$1" work="$2" data="$3"
here="$(cd "$(dirname "$0")" && pwd)"
cmake="${CMAKE:-cmake}" python="${PYTHON:-/usr/bin/python3}"
rm -rf "$work"
"$cmake" --install "$build" --prefix "$work/prefix" > "$work.install.log" 2>&1 || { cat "$work.install.log"; exit 1; }
test -f "$work/prefix/include/curvaturecycles/vtkFundamentalCycles.h"
"$cmake" -S "$here" -B "$work/example" -DCMAKE_BUILD_TYPE=Release \
  -DCurvatureCycles_DIR="$work/prefix/lib/cmake/CurvatureCycles" > "$work.configure.log" 2>&1 ||
  { cat "$work.configure.log"; exit 1; }
"$cmake" --build "$work/example" -j 2
# The package's CurvatureCycles_PYTHONPATH is the prefix's Python folder (it was once the
# prefix of Eigen, whose config, found by ours, overwrote PACKAGE_PREFIX_DIR).
pythonpath="$(sed -n 's/^-- CurvatureCycles_PYTHONPATH: //p' "$work.configure.log")"
[ "$pythonpath" = "$work/prefix/lib/python3/dist-packages" ] ||
  { echo "CurvatureCycles_PYTHONPATH is '$pythonpath', not $work/prefix/lib/python3/dist-packages"; exit 1; }
"$work/example/FundamentalCyclesExample" "$data/genus3.off" "$work/cycles.vtp" | tee "$work.run.log"
grep -q "^6 cycles" "$work.run.log" || { echo "expected 6 cycles on genus3.off"; exit 1; }
"$work/example/CurvaturePipelineExample" "$data/genus3.off" "$work/curvature-cycles.vtp" | tee "$work.pipeline.log"
grep -q "^6 cycles" "$work.pipeline.log" || { echo "expected 6 merged cycles on genus3.off"; exit 1; }
"$work/example/CoreCyclesExample" "$data/genus3.off" | tee "$work.core.log"
grep -q "^6 cycles" "$work.core.log" || { echo "expected 6 cycles from the core alone on genus3.off"; exit 1; }
# The installed command line finds the installed module and core (INSTALL_RPATH), not the
# build tree's.
LD_LIBRARY_PATH= "$work/prefix/bin/curvature-cycles" "$data/genus3.off" --json -o "$work/cli.vtp" \
  > "$work.cli.json"
grep -q '"genus": 3' "$work.cli.json" || { echo "installed curvature-cycles: no genus 3 in its report"; exit 1; }
# The installed Python package, with nothing from the build tree on the path.
PYTHONPATH="$pythonpath" "$python" -c \
  "from curvaturecycles import vtkFundamentalCycles; print('installed python package:', vtkFundamentalCycles.__name__)"
