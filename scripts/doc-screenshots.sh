#!/usr/bin/env bash
# Regenerates the screenshots in docs/images/ with chirotrack --screenshot on the
# demo project (built once in the cache folder). Needs a build (make build).
set -euo pipefail
cd "$(dirname "$0")/.."
app=${BUILD:-build}/bin/chirotrack
shot() {
  local out=$1
  shift
  xvfb-run -a -s "-screen 0 1920x1080x24" "$app" --demo "$@" --screenshot "docs/images/$out"
  echo "docs/images/$out"
}
mkdir -p docs/images
shot workbench-grid.png --frame 2 --screenshot-3d docs/images/view3d-top.png
echo docs/images/view3d-top.png
shot predictions-zoomed.png --frame 2 --camera 5 --zoom 6
shot labels-epipolar.png --frame 1 --camera 5 --zoom 6
# The tuning and latent guides' pictures: two runs, a GPDM and its samples on
# the demo labelled in every frame (its own folder beside the demo's).
xvfb-run -a -s "-screen 0 1920x1080x24" "$app" --doc-tour docs/images
