#!/usr/bin/env bash
# Builds the module, the command line and the C++ tests with AddressSanitizer and
# UndefinedBehaviorSanitizer (GCC's -fsanitize=address,undefined) and runs them: every C++ test and
# every command-line test, the leak checker on except in the tests that render (the GL driver and
# VTK's rendering keep allocations to the end of the process, which LeakSanitizer reports). Any
# report fails the run: a test whose program reports exits 99 (address, leak) or 98 (undefined
# behaviour), which no test accepts, and the reports are also written to BUILD_DIR/sanitizer-logs
# and printed.
#
# Usage: scripts/sanitize.sh [paraview|vtk] [BUILD_DIR]   (default: paraview, build-asan)
# Needs what scripts/build.sh needs for the flavour (scripts/install-deps.sh installs it). The
# plugin and Python tests are left out: they load the module into an uninstrumented pvpython or
# python. About 4 minutes to build and 7 to test on two cores.
set -euo pipefail
flavour="${1:-paraview}"
top="$(cd "$(dirname "$0")/.." && pwd)"
dir="${2:-$top/build-asan}"
case "$flavour" in
  paraview) opts=(-DAQM_USE_PARAVIEW=ON) ;;
  vtk) opts=(-DAQM_USE_PARAVIEW=OFF -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/vtk-9.1) ;;
  *) echo "usage: $0 [paraview|vtk] [BUILD_DIR]" >&2; exit 2 ;;
esac
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
mkdir -p "$dir"
cmake -S "$top" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON \
  -DAQM_TEST_TIMEOUT_SCALE=5 -DAQM_WRAP_PYTHON=OFF "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_EXE_LINKER_FLAGS=$flags" \
  "-DCMAKE_SHARED_LINKER_FLAGS=$flags" "${opts[@]}" >"$dir/sanitize.configure.log" 2>&1 ||
  { tail -30 "$dir/sanitize.configure.log" >&2; exit 1; }
cmake --build "$dir" -j"$(nproc)"

logs="$dir/sanitizer-logs"
rm -rf "$logs"
mkdir -p "$logs"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:exitcode=98:log_path=$logs/ubsan"
# Leaves out what loads the module into an uninstrumented interpreter (plugin, install, Python).
skip='Plugin|Install|Python'
rendering='TestPackingImage|TestMeshImages|CLI\.Png'
status=0
cd "$dir"
run_ctest() { xvfb-run -a -s "-screen 0 1024x768x24 -noreset" ctest -j"$(nproc)" --timeout 1500 "$@"; }
ASAN_OPTIONS="detect_leaks=1:exitcode=99:log_path=$logs/asan" run_ctest -E "$skip|$rendering" ||
  status=1
ASAN_OPTIONS="detect_leaks=0:exitcode=99:log_path=$logs/asan" run_ctest -E "$skip" -R "$rendering" ||
  status=1
if compgen -G "$logs/*" >/dev/null; then
  echo "sanitizer reports:" >&2
  cat "$logs"/* >&2
  status=1
fi
if [[ $status -eq 0 ]]; then
  echo "sanitize: every test passed with no sanitizer report"
else
  echo "sanitize: FAILED (see above and $dir/Testing/Temporary/LastTest.log)" >&2
fi
exit $status
