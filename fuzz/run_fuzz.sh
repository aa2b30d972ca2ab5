#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in their own build folder and runs each on a seed corpus
# from the repository (data/ surfaces under 64 KB, tests/data inputs); the regression inputs in
# tests/data/fuzz/<target>/ (every crash found so far) run first.
# Usage: fuzz/run_fuzz.sh BUILD_DIR [RUNS_PER_TARGET]   (exit 77: no clang, skipped)
# By default a run is deterministic (fixed seed, fixed number of inputs, a fresh corpus each time),
# so the test suite gives the same answer on every machine. To explore, set ZOME_FUZZ_SECONDS=N:
# each target then runs N seconds with a random seed and keeps its growing corpus.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
dir="${1:?usage: run_fuzz.sh BUILD_DIR [RUNS]}"
runs="${2:-12000}"
seconds="${ZOME_FUZZ_SECONDS:-}"
command -v clang++ >/dev/null || { echo "run_fuzz: clang++ not found, fuzzing skipped"; exit 77; }
flags=(-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DZOME_FUZZ=ON -DZOME_BUILD_TESTS=OFF
       -DZOME_BUILD_GUI=OFF)
command -v ninja >/dev/null && flags+=(-G Ninja)
if command -v ccache >/dev/null; then
  flags+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$src" CCACHE_NOHASHDIR=1
fi
[ -f "$dir/CMakeCache.txt" ] || cmake -S "$src" -B "$dir" "${flags[@]}" >/dev/null
targets=(fuzz_mesh_readers fuzz_model_json fuzz_vzome_roundtrip fuzz_input_repair)
# A build failure must say so: the build's own messages are kept in a log and its tail printed.
if ! cmake --build "$dir" --target "${targets[@]}" >"$dir/build.log" 2>&1; then
  echo "run_fuzz: building the fuzz targets failed (log: $dir/build.log)"
  grep -E "error|undefined reference" "$dir/build.log" | head -20
  exit 1
fi
status=0
for t in "${targets[@]}"; do
  corpus="$dir/corpus/$t"
  [ -n "$seconds" ] || rm -rf "$corpus"
  mkdir -p "$corpus" "$dir/crashes"
  if [ "$t" = fuzz_mesh_readers ] || [ "$t" = fuzz_input_repair ]; then
    # The first byte of an input chooses the format; fuzz_input_repair reads a second byte, the
    # cut mode (0: none, 1: auto; see the targets' sources).
    for f in "$src"/data/*.* "$src"/tests/data/broken/*; do
      [ -f "$f" ] && [ "$(stat -c %s "$f")" -lt 65536 ] || continue
      case "${f##*.}" in obj) tag=o ;; off) tag=f ;; ply) tag=p ;; stl) tag=s ;; *) continue ;; esac
      if [ "$t" = fuzz_mesh_readers ]; then
        { printf '%s' "$tag"; cat "$f"; } >"$corpus/seed_$(basename "$f")"
      else
        { printf '%s\x00' "$tag"; cat "$f"; } >"$corpus/seed_$(basename "$f")"
        { printf '%s\x01' "$tag"; cat "$f"; } >"$corpus/seed_cut_$(basename "$f")"
      fi
    done
  else
    for f in "$src"/tests/data/models/*.json "$src"/tests/data/check/*.json "$src"/docs/examples/*.json; do
      [ -f "$f" ] && [ "$(stat -c %s "$f")" -lt 65536 ] && cp "$f" "$corpus/seed_$(basename "$f")"
    done
  fi
  regressions=("$src/tests/data/fuzz/$t"/*)
  if [ -e "${regressions[0]}" ]; then
    "$dir/fuzz/$t" "${regressions[@]}" >"$dir/$t.regressions.log" 2>&1 || { echo "run_fuzz: $t fails a regression input (see $dir/$t.regressions.log)"; status=1; }
  fi
  if [ -n "$seconds" ]; then budget=(-max_total_time="$seconds"); else budget=(-seed=1 -runs="$runs"); fi
  if "$dir/fuzz/$t" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$dir/crashes/$t-" "$corpus" >"$dir/$t.log" 2>&1; then
    echo "run_fuzz: $t: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$dir/$t.log" | grep -o '[0-9]*$') inputs, no crash"
  else
    echo "run_fuzz: $t CRASHED; the input is in $dir/crashes/ (log: $dir/$t.log)"
    tail -30 "$dir/$t.log"
    status=1
  fi
done
exit $status
