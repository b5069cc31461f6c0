#!/bin/bash
# Gmsh (BAMG + blossom full-quad recombination) against aqmesh on the analytic-metric cases of Data/,
# both measured by the plugin's QuadMeshQuality filter against the same analytic metric.
#
#   bash Benchmarks/gmsh/run.sh [OUTDIR]        (default OUTDIR: Benchmarks/gmsh/out)
#
# Environment: AQM_BUILD (default: <repo>/build, the ParaView-flavour build tree holding bin/aqmesh
# and the plugin), GMSH_BOUNDARY (default "segments chains": the Gmsh boundary variants to run, see
# write_geo.py), GMSH_REPEATS (default 4): extra Gmsh runs per case and variant whose only difference
# is the output file name; Gmsh 4.8.4's result depends on such incidental things (its heap layout),
# so their spread is printed under the table; GMSH_TIMEOUT (default 600): seconds per Gmsh run, a
# run cut off counts as failed and its case and variant get no repeats.  Installs Debian's gmsh if it is missing.  Prints one Markdown table, also written
# to OUTDIR/table.md; every .geo, mesh, log, time and JSON file stays in OUTDIR.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${AQM_BUILD:-$top/build}
out=${1:-$here/out}
aqmesh=$build/bin/aqmesh
plugin=$build/lib/paraview-5.11/plugins/AnisotropicQuadMesher/AnisotropicQuadMesher.so
cases=(fig10_disk rect30 boundary_layer holes_reentrant cylinder_layer step_layers ramp_layers) # fig11_domain: metric from smoothing, no formula
read -r -a variants <<< "${GMSH_BOUNDARY:-segments chains}"
repeats=${GMSH_REPEATS:-4}
limit=${GMSH_TIMEOUT:-600} # seconds per Gmsh run; a run cut off counts as failed

for f in "$aqmesh" "$plugin"; do
  [ -e "$f" ] || { echo "missing $f (build the ParaView flavour first, or set AQM_BUILD)" >&2; exit 1; }
done
command -v pvpython > /dev/null || { echo "pvpython not found (Debian package paraview)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "/usr/bin/time not found (Debian package time)" >&2; exit 1; }

if ! command -v gmsh > /dev/null; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  echo "installing gmsh (apt-get)" >&2
  if ! $sudo apt-get install -y gmsh > /dev/null; then
    $sudo apt-get update > /dev/null
    $sudo apt-get install -y gmsh > /dev/null
  fi
fi

mkdir -p "$out/spread"
rm -f "$out"/*.json "$out"/*.time "$out"/*.failed "$out"/table.md "$out"/spread/*
echo "gmsh $(gmsh --version 2>&1 | tail -1), aqmesh from $build, output in $out, $(nproc) cores" >&2

# run NAME LOG COMMAND...: runs COMMAND timed ("seconds peak-KB" into NAME.time), output to LOG
run() {
  local name=$1 log=$2
  shift 2
  if ! /usr/bin/time -f "%e %M" -o "$out/$name.time" "$@" > "$log" 2>&1; then
    echo "FAILED: $* (see $log)" >&2
    touch "$out/$name.failed"
    return 1
  fi
}

measure() {
  local name=$1 mesh=$2 case=$3
  if ! pvpython --no-mpi "$here/measure.py" "$plugin" "$mesh" "$case" > "$out/$name.json" 2> "$out/$name.measure.log"; then
    echo "FAILED: measuring $mesh (see $out/$name.measure.log)" >&2
    touch "$out/$name.failed"
    rm -f "$out/$name.json"
  fi
}

for case in "${cases[@]}"; do
  echo "== $case" >&2
  for v in "${variants[@]}"; do
    name=$case.gmsh-$v
    pvpython --no-mpi "$here/write_geo.py" "$top/Data/$case.vtp" "$case" "$out/$name.geo" --boundary="$v" >&2
    # Gmsh writes line and vertex cells too; measure.py keeps only the quads and triangles
    if run "$name" "$out/$name.log" timeout "$limit" gmsh -2 -format vtk "$out/$name.geo" -o "$out/$name.vtk"; then
      measure "$name" "$out/$name.vtk" "$case"
    else
      echo "gmsh on $name: no mesh within ${limit} s or an error (see $out/$name.log); no repeats" >&2
      continue
    fi
    for r in $(seq 1 "$repeats"); do
      rname=spread/$name.rep$r
      mesh=$out/$rname.$(printf "%${r}s" | tr ' ' x).vtk # output names of different lengths
      if timeout "$limit" gmsh -2 -format vtk "$out/$name.geo" -o "$mesh" > "$out/$rname.log" 2>&1; then
        measure "$rname" "$mesh" "$case"
      else
        echo "FAILED: gmsh repeat $r of $name (see $out/$rname.log)" >&2
      fi
    done
  done
  name=$case.aqmesh
  if run "$name" "$out/$name.log" "$aqmesh" "$top/Data/$case.vtp" "$out/$name.vtu" \
      --direction X2 --size BaseSize --aspect AspectRatio; then
    measure "$name" "$out/$name.vtu" "$case"
  fi
done

python3 "$here/table.py" "$out" "${cases[@]}" -- "${variants[@]/#/gmsh-}" aqmesh | tee "$out/table.md"
