#!/usr/bin/env bash
# The huge-input benchmark: the lion head (16 674 triangles) and the same surface subdivided to
# 1 067 136 triangles (made here, in a temporary folder), each rationalized at the same scale;
# prints wall time, peak memory (maximum resident set) and the growth time of each run.
# Usage: bench/huge_input.sh [BUILD_DIR]   (default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/release}"
zome="$build/apps/zome/zome"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$build/bench/zome_subdivide" data/lion_head_disk.off "$tmp/lion_1m.off" 3
printf '| input | triangles | wall s | peak MB | rationalize() s | growth s | faces | working faces | check |\n|---|---|---|---|---|---|---|---|---|\n'
for input in data/lion_head_disk.off "$tmp/lion_1m.off"; do
  /usr/bin/time -f '%e %M' -o "$tmp/time" "$zome" rationalize "$input" -o "$tmp/m.zome.json" --faces 300 --tries 1 \
    --report "$tmp/r.json" --quiet >/dev/null
  read -r wall kb <"$tmp/time"
  python3 - "$tmp/r.json" "$input" "$wall" "$kb" "$("$zome" check "$tmp/m.zome.json" | tail -1)" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
name = sys.argv[2].split('/')[-1]
sp = r["surfacePreparation"]
print(f"| {name} | {sp['inputFaces']} | {float(sys.argv[3]):.1f} | {int(sys.argv[4]) / 1024:.0f} | {r['seconds']:.1f} | {r['growSeconds']:.1f} | "
      f"{r['faces']} | {sp['workingFaces']} | {sys.argv[5]} |")
PY
done
