#!/usr/bin/env bash
# Remakes the Zome Studio pictures of the README (docs/images/studio_nefertiti.00N.png) with the
# studio's own batch mode under a virtual display: scripts/screenshots.sh (after scripts/demo.sh,
# which grows out/nefertiti_disk.zome.json; it is grown here if missing).
set -euo pipefail
cd "$(dirname "$0")/.."
zome=build/release/apps/zome/zome
studio=build/release/bin/zome-studio
[ -x "$studio" ] || bash scripts/build.sh release
if [ ! -f out/nefertiti_disk.zome.json ]; then
  mkdir -p out
  "$zome" rationalize data/nefertiti_disk.off -o out/nefertiti_disk.zome.json --faces 300
fi
xvfb-run -a "$studio" -b docs/examples/studio_screenshot.ofs
ls -l docs/images/studio_nefertiti.*.png
