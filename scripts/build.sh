#!/usr/bin/env bash
# Configures and builds one flavour. Usage: scripts/build.sh [paraview|vtk] [BUILD_DIR]
set -euo pipefail
flavour="${1:-paraview}"
top="$(cd "$(dirname "$0")/.." && pwd)"
dir="${2:-$top/build}"
[[ "$flavour" == vtk && -z "${2:-}" ]] && dir="$top/build-vtk"
case "$flavour" in
  paraview) opts=(-DAQM_USE_PARAVIEW=ON) ;;
  vtk) opts=(-DAQM_USE_PARAVIEW=OFF -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/vtk-9.1) ;;
  *) echo "usage: $0 [paraview|vtk] [BUILD_DIR]" >&2; exit 2 ;;
esac
cmake -S "$top" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON "${opts[@]}" >"$dir.configure.log" 2>&1 ||
  { tail -30 "$dir.configure.log" >&2; exit 1; }
cmake --build "$dir" -j"$(nproc)"
