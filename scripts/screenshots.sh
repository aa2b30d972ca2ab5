#!/usr/bin/env bash
# Remakes the Zome Studio pictures of the README (docs/images/studio_nefertiti.00N.png) with the
# studio's own batch mode under a virtual display: scripts/screenshots.sh (after scripts/demo.sh,
# which grows out/nefertiti_disk.zome.json; it is grown here if missing). Then the window during a
# live growth (docs/images/studio_live_growth.png): the studio runs docs/examples/screenshot_live.ofs
# with its window on a virtual display, photographed (ImageMagick's import) a few seconds in.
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

# The window half way through a live growth (the time of the picture depends on the machine's
# speed: ZOME_LIVE_SHOT_SECONDS, default 2.6; at 3.5 s the faster engine of 2026-12-24 is 80 % done).
display=:$(( 90 + RANDOM % 100 ))
Xvfb "$display" -screen 0 1280x800x24 >/dev/null 2>&1 &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null || true' EXIT
sleep 1
config=$(mktemp -d)
DISPLAY=$display XDG_CONFIG_HOME=$config ZOME_STUDIO_PLUGIN_PATH=build/release/plugins \
  "$studio" -c docs/examples/screenshot_live.ofs >/dev/null 2>&1 &
growth=$!
sleep "${ZOME_LIVE_SHOT_SECONDS:-2.6}"
DISPLAY=$display import -window root docs/images/studio_live_growth.png
wait "$growth" || true
rm -rf "$config"
ls -l docs/images/studio_live_growth.png
