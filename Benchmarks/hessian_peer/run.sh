#!/bin/bash
# aqmesh's mesh adaptation (quads from a solution's Hessian) against FreeFem++'s adaptmesh (BAMG's
# anisotropic triangles) on the front of Data/front_solution.vtp, at the same vertex counts.
#
#   bash Benchmarks/hessian_peer/run.sh [OUTDIR] [N ...]     (default OUTDIR: Benchmarks/hessian_peer/out)
#
# Environment: AQM_BUILD (default <repo>/build: a build tree holding bin/aqmesh, either flavour).
# Installs Debian's freefem++ (LGPL; a benchmark dependency only, run as its own process) if it is
# missing. Prints one Markdown table, also written to OUTDIR/table.md. See README.md here.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${AQM_BUILD:-$top/build}
out=${1:-$here/out}
shift || true
aqmesh=$build/bin/aqmesh
[ -x "$aqmesh" ] || { echo "missing $aqmesh (build first, or set AQM_BUILD)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "/usr/bin/time not found (Debian package time)" >&2; exit 1; }
/usr/bin/python3 -c "import vtk" 2> /dev/null ||
  { echo "/usr/bin/python3 cannot import vtk (Debian package python3-paraview or python3-vtk9)" >&2; exit 1; }
if ! command -v FreeFem++ > /dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  echo "installing freefem++ (apt-get)" >&2
  if ! $sudo apt-get install -y -q --no-install-recommends freefem++ > /dev/null; then
    $sudo apt-get update -q > /dev/null
    $sudo apt-get install -y -q --no-install-recommends freefem++ > /dev/null
  fi
fi
mkdir -p "$out"
echo "$(FreeFem++ 2>&1 | head -1 || true); aqmesh from $build, output in $out, $(nproc) cores" >&2
/usr/bin/python3 "$here/run.py" "$aqmesh" "$out" "$@" | tee "$out/table.md"
