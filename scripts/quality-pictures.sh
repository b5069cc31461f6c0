#!/bin/bash
# Pictures of where the meshes miss the metric, for docs/limits.md, docs/mesh.md and README.md:
# docs/images/fig10_alignment.png, docs/images/holes_edge_ratio.png and the others that
# Examples/quality_pictures.py lists (the layers, the rotation, 9-node quads, the step's boundary
# curves), under pvbatch and Xvfb. Needs a built ParaView-flavour tree (bash scripts/build.sh).
#   bash scripts/quality-pictures.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$here/build}" && pwd)"
out="${2:-$here/docs/images}"
plugin="$build/lib/paraview-5.11/plugins/AnisotropicQuadMesher/AnisotropicQuadMesher.so"
[ -f "$plugin" ] || { echo "no plugin at $plugin: build first (bash scripts/build.sh)" >&2; exit 1; }
xvfb-run -a -s "-screen 0 1024x768x24 -noreset" pvbatch --no-mpi "$here/Examples/quality_pictures.py" \
  --plugin "$plugin" --data "$here/Data" --out "$out"
