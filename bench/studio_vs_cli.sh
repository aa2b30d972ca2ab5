#!/usr/bin/env bash
# Studio vs CLI: the time to grow the same model by `zome rationalize` and in Zome Studio's window
# (the growth driven by the Rationalize plugin with the live view drawing: the viewer is the
# window's, refreshed at 15-20 Hz), for bundled surfaces at ~500 and ~1500 faces. Runs alternate
# CLI / studio so a change of the machine's load hits both; prints each pair's medians over RUNS
# runs, their ratio and whether the two models are the same file (cmp).
# Wall = the whole process (start-up, loading, preparation, growth, writing the model); grow =
# the report's "growSeconds" (`--report` / zomerationalize.report): the growth alone, in each process.
# Usage: bench/studio_vs_cli.sh [BUILD_DIR] [RUNS] [SURFACE:FACES ...]
#   (default build/release, 3 runs, nefertiti_disk.off and hemisphere_disk.obj at 500 and 1500).
# ZOME_BENCH_STUDIO=batch runs the studio as `zome-studio -b` instead (no window: the growth, the
# engine's events and the snapshot copies without the drawing).
# Needs xvfb-run (the window is shown on a virtual display; Mesa llvmpipe draws it; its size:
# ZOME_BENCH_SCREEN, default 1600x1200). Each studio run's line on stderr has the viewer's frame
# statistics (frames, coarse ones, ms drawing, window repaints: ZOME_STUDIO_FRAME_STATS).
set -euo pipefail
cd "$(dirname "$0")/.."
# One virtual display for every run (so the studio's wall time has no X server start-up in it).
if [ -z "${DISPLAY:-}" ]; then
  command -v xvfb-run >/dev/null || { echo "studio_vs_cli: xvfb-run is needed" >&2; exit 2; }
  exec xvfb-run -a -s "-screen 0 ${ZOME_BENCH_SCREEN:-1600x1200}x24" "$0" "$@"
fi
build="${1:-build/release}"
runs="${2:-3}"
shift $(( $# > 2 ? 2 : $# ))
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(nefertiti_disk.off:500 nefertiti_disk.off:1500 hemisphere_disk.obj:500 hemisphere_disk.obj:1500)
zome="$build/apps/zome/zome"
studio="$build/bin/zome-studio"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
export XDG_CONFIG_HOME="$tmp/config" ZOME_STUDIO_PLUGIN_PATH="$build/plugins"
mode="${ZOME_BENCH_STUDIO:-window}"
batchFlag=()
[ "$mode" = batch ] && batchFlag=(-b)
now() { date +%s.%N; }
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%+.0f %%", (b / a - 1) * 100}'; }

echo "studio: $mode; $runs runs each; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '| surface | faces asked | faces | CLI wall s | studio wall s | wall ratio | CLI grow s | studio grow s | grow ratio | same model |\n'
printf '|---|---|---|---|---|---|---|---|---|---|\n'
for c in "${cases[@]}"; do
  surface="data/${c%%:*}"
  faces="${c##*:}"
  cat >"$tmp/grow.ofs" <<JS
var s = core.loadObject("$surface");
zomerationalize.setFaces($faces);
var m = zomerationalize.grow(s);
core.saveObject(m, "$tmp/studio.zome.json");
var r = JSON.parse(zomerationalize.report(m));
print("grow-seconds " + r.growSeconds + " faces " + r.faces);
core.exitApplication();
JS
  cliWall=() studioWall=() cliGrow=() studioGrow=() same=yes
  for ((i = 0; i < runs; ++i)); do
    t0=$(now)
    "$zome" rationalize "$surface" --faces "$faces" -o "$tmp/cli.zome.json" --report "$tmp/cli.json" --quiet >/dev/null
    t1=$(now)
    cliWall+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')")
    cliGrow+=("$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["growSeconds"])' "$tmp/cli.json")")
    t0=$(now)
    ZOME_STUDIO_FRAME_STATS=1 "$studio" "${batchFlag[@]}" -c "$tmp/grow.ofs" >"$tmp/studio.out" 2>&1
    t1=$(now)
    studioWall+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')")
    studioGrow+=("$(grep -o 'grow-seconds [0-9.e+-]*' "$tmp/studio.out" | awk '{print $2}')")
    cmp -s "$tmp/cli.zome.json" "$tmp/studio.zome.json" || same=no
    echo "  $c run $i: CLI ${cliWall[-1]} s (grow ${cliGrow[-1]}), studio ${studioWall[-1]} s (grow ${studioGrow[-1]}); $(grep -o 'viewer: .*' "$tmp/studio.out" || echo 'no viewer')" >&2
  done
  got=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["faces"])' "$tmp/cli.json")
  cw=$(median "${cliWall[@]}") sw=$(median "${studioWall[@]}") cg=$(median "${cliGrow[@]}") sg=$(median "${studioGrow[@]}")
  printf '| %s | %s | %s | %.1f | %.1f | %s | %.1f | %.1f | %s | %s |\n' "${c%%:*}" "$faces" "$got" "$cw" "$sw" \
    "$(ratio "$cw" "$sw")" "$cg" "$sg" "$(ratio "$cg" "$sg")" "$same"
done
