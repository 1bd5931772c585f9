#!/usr/bin/env bash
# Build everything in build-asan with AddressSanitizer + UndefinedBehaviorSanitizer
# (CURVATURECYCLES_SANITIZE=ON) and run the whole CTest suite there, in two passes:
#
#  1. the native tests (Core, Cxx, benchmarks' smoke tests) with leak detection;
#  2. with libasan preloaded and without leak detection: the tests that start
#     /usr/bin/python3 (Python tests, Python examples) and the image tests (*Picture*).
#     The instrumented Python module needs the ASan runtime first in the process and the
#     interpreter is not linked against it ("ASan runtime does not come first in initial
#     library list"); CPython does not free its interned objects at exit, and Mesa's
#     OpenGL driver (dlopened, not instrumented) leaves ~100 bytes that LeakSanitizer
#     reports from an unknown module. The CLI started by these tests inherits the preload
#     and the options. Example-Cxx-Installed also runs here: its standalone build
#     (cmake, make, g++) runs with the preload, and its program links the instrumented library.
#
# The ParaView plugin test is excluded: it compiles the module again against ParaView's own
# VTK (Plugin/README.md), not this instrumented build, and takes minutes of its own.
#
#   bash Utilities/sanitize.sh          # as root or with sudo (Utilities/setup.sh installs packages)
#
# Environment: CURVATURECYCLES_ASAN_BUILD (default build-asan), CTEST_PARALLEL_LEVEL.
set -euo pipefail
cd "$(dirname "$0")/.."

build="${CURVATURECYCLES_ASAN_BUILD:-build-asan}"
# -O1 -g1 (line tables): quick to compile on two cores, readable reports. -DNDEBUG as in
# Release: without it VTK's test driver turns on floating-point traps, and Mesa's software
# OpenGL (llvmpipe) then dies of SIGFPE inside glXCreateContext in the image tests. Build
# type None so that no per-configuration flags override these; CXXFLAGS only count when
# the build folder is first configured (remove it to change them).
CXXFLAGS="-O1 -g1 -DNDEBUG" CFLAGS="-O1 -g1 -DNDEBUG" CURVATURECYCLES_BUILD="$build" \
  CURVATURECYCLES_CMAKE_ARGS="-DCURVATURECYCLES_SANITIZE=ON -DCMAKE_BUILD_TYPE=None -DCURVATURECYCLES_TEST_PARAVIEW_PLUGIN=OFF" \
  bash Utilities/setup.sh

grep -q '^CURVATURECYCLES_SANITIZE:BOOL=ON' "$build/CMakeCache.txt" ||
  { echo "sanitize.sh: $build is not a sanitizer build" >&2; exit 1; }

export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
jobs="${CTEST_PARALLEL_LEVEL:-2}"
pass2_tests='^(Python-|Example-)|Picture'
plugin_tests='ParaViewPlugin|Plugin\.'

status=0
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1 \
  ctest --test-dir "$build" -j "$jobs" --output-on-failure -E "$pass2_tests|$plugin_tests" || status=1

libasan="$(gcc -print-file-name=libasan.so)"
[ -f "$libasan" ] || { echo "sanitize.sh: libasan.so not found (gcc $libasan)" >&2; exit 1; }
LD_PRELOAD="$libasan" PYTHONMALLOC=malloc ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
  ctest --test-dir "$build" -j "$jobs" --output-on-failure -R "$pass2_tests" -E "$plugin_tests" || status=1

[ "$status" -eq 0 ] && echo "sanitize.sh: all tests clean under ASan+UBSan" >&2
exit "$status"
