#!/bin/bash
# Regions (material interfaces) against one domain: Data/materials.vtp meshed by aqmesh with and
# without --regions Region at its sizes times SCALES (each run its own process, the .vtu written),
# side by side: quads, wall time, peak memory (GNU time's maximum resident set), the time per stage,
# and the quality summary's main figures.
#
#   bash Benchmarks/regions.sh [SCALES]     (default "1 0.1 0.03"; 0.03 is about 900,000 quads)
#
# Environment: AQM_BUILD (default <repo>/build, a tree holding bin/aqmesh). Installs GNU time if
# it is missing. Prints one Markdown table; the outputs go to a temporary directory that is removed.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/.." && pwd)
aqmesh=${AQM_BUILD:-$top/build}/bin/aqmesh
[ -x "$aqmesh" ] || { echo "missing $aqmesh (build first: bash scripts/build.sh)" >&2; exit 1; }
# GNU time (Debian's package time) for the peak memory: installed if missing.
[ -x /usr/bin/time ] || { apt-get update -qq && apt-get install -y -qq time > /dev/null; } ||
  { echo "GNU time is missing and could not be installed (apt-get install time, as root)" >&2; exit 1; }
read -r -a scales <<< "${1:-1 0.1 0.03}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "| size scale | run | quads | wall s | peak MB | packing / smoothing s | in band | metric SJ min / mean | alignment median / p90 | elements / metric area | irregular |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for scale in "${scales[@]}"; do
  for run in "one domain" "regions"; do
    extra=()
    [ "$run" = regions ] && extra=(--regions Region)
    /usr/bin/time -f "%e %M" -o "$work/time" "$aqmesh" "$top/Data/materials.vtp" "$work/out.vtu" \
      --direction X2 --size BaseSize --aspect AspectRatio --size-scale "$scale" "${extra[@]}" \
      --stats --no-progress > "$work/stats.json"
    read -r wall kb < "$work/time"
    python3 - "$work/stats.json" "$scale" "$run" "$wall" "$kb" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
m, t = j["Mesh"], j["Timings"]
print("| %s | %s | %d | %s | %.0f | %.2f / %.2f | %.3f | %.2f / %.3f | %.2f / %.1f | %.3f | %.1f%% |" % (
    sys.argv[2], sys.argv[3], m["Quads"], sys.argv[4], int(sys.argv[5]) / 1024.0, t["Packing"],
    t["Smoothing"], m["EdgesInBand"], m["MetricJacobianMin"], m["MetricJacobianMean"],
    m["AlignmentMedian"], m["AlignmentP90"], m["ElementsOverMetricArea"],
    100.0 * m["IrregularVertices"]))
EOF
  done
done
