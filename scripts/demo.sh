#!/usr/bin/env bash
# The main job on the bundled example (the paper's Figure 10 case): installs, builds, meshes the disk
# with anisotropic quads, writes demo/fig10.vtu (the mesh), demo/fig10.png (its picture) and
# demo/fig10_packed.vtp (the packed cells), and prints the figures. Idempotent.
set -euo pipefail
top="$(cd "$(dirname "$0")/.." && pwd)"
"$top/scripts/install-deps.sh" paraview
"$top/scripts/build.sh" paraview >/dev/null
mkdir -p "$top/demo"
xvfb-run -a -s "-screen 0 1024x768x24" "$top/build/bin/aqmesh" "$top/Data/fig10_disk.vtp" "$top/demo/fig10.vtu" \
  --direction X2 --size BaseSize --aspect AspectRatio \
  --packed "$top/demo/fig10_packed.vtp" --png "$top/demo/fig10.png" --stats
echo "wrote $top/demo/fig10.vtu, $top/demo/fig10.png and $top/demo/fig10_packed.vtp"
