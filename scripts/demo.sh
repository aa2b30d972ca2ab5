#!/usr/bin/env bash
# The main job: installs what is missing, builds, and rationalizes the bundled default surface.
# Usage: scripts/demo.sh [INPUT] — writes out/<name>.zome.json (+ report) and validates it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh release
zome=build/release/apps/zome/zome
input="${1:-data/nefertiti_disk.off}"
name="$(basename "${input%.*}")"
mkdir -p out
"$zome" inspect "$input"
"$zome" rationalize "$input" -o "out/$name.zome.json" --faces 300 --report "out/$name.report.json"
"$zome" check "out/$name.zome.json" --surface "$input"
