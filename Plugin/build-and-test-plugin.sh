#!/usr/bin/env bash
# Configure, build and test the ParaView plugin in its own build directory, against the
# private ParaView 5.11 prefix of Plugin/setup-paraview.sh.
#
#   Plugin/build-and-test-plugin.sh [BUILD_DIR]     (default: <source>/build/plugin)
#
# The system-VTK configure registers this script as the CTest test
# CurvatureCycles.ParaViewPlugin (Plugin/SystemVTKTests.cmake), so the README's one `ctest`
# covers the plugin too. The prefix is made here if it is missing (download + unpack only;
# the apt-get install of its runtime dependencies belongs to .ci/setup.sh, which runs
# Plugin/setup-paraview.sh as root).
#
# Environment:
#   CURVATURECYCLES_CACHE   cache of the ParaView prefix (default: ~/.cache/curvaturecycles)
#   CMAKE, CTEST            programs to use (default: cmake, ctest from PATH)
#   JOBS                    parallel build jobs (default: 2)
#   CI=true                 warnings in the project's own files become errors
#   CURVATURECYCLES_TEST_MPI  ON (default) or OFF: run the 2-rank pvbatch test (passed to the
#                           configure each time, so a cache from before it was on follows too)
#   CURVATURECYCLES_CLI     the curvature-cycles program of a system-VTK build (the CTest test
#                           CurvatureCycles.ParaViewPlugin sets it): the GUI recipe test
#                           compares the GUI's cycles with its --curvature output; without it
#                           that test is registered disabled
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source_dir="$(cd "${here}/.." && pwd)"
build_dir="${1:-${source_dir}/build/plugin}"
cmake="${CMAKE:-cmake}"
ctest="${CTEST:-ctest}"
jobs="${JOBS:-2}"

step() { echo "build-and-test-plugin: $*"; }

start=$(date +%s)
pv_line="$(bash "${here}/setup-paraview.sh" --no-deps | tail -n 1)"
case "${pv_line}" in
  ParaView_DIR=*) paraview_dir="${pv_line#ParaView_DIR=}" ;;
  *)
    step "setup-paraview.sh did not print ParaView_DIR (got '${pv_line}')"
    exit 1
    ;;
esac
t_setup=$(date +%s)

# As in Utilities/setup.sh: in CI, warnings in the project's own files are errors.
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON

step "configure ${build_dir} against ${paraview_dir}"
"${cmake}" -S "${source_dir}" -B "${build_dir}" \
  -DCURVATURECYCLES_PARAVIEW_PLUGIN=ON \
  -DCURVATURECYCLES_WARNINGS_AS_ERRORS="${werror}" \
  -DCURVATURECYCLES_TEST_MPI="${CURVATURECYCLES_TEST_MPI:-ON}" \
  -DCURVATURECYCLES_CLI="${CURVATURECYCLES_CLI:-}" \
  -DParaView_DIR="${paraview_dir}" \
  -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DBUILD_TESTING=ON
t_configure=$(date +%s)

step "build"
"${cmake}" --build "${build_dir}" --parallel "${jobs}"
t_build=$(date +%s)

step "test"
"${ctest}" --test-dir "${build_dir}" --output-on-failure
t_test=$(date +%s)

step "timings: prefix $((t_setup - start)) s, configure $((t_configure - t_setup)) s," \
  "build $((t_build - t_configure)) s, tests $((t_test - t_build)) s"
