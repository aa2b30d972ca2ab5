#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the release and the sanitizer
# (-fsanitize=address,undefined) configurations, and runs every test in both.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs="$(nproc)"
status=0
for kind in release asan; do
  bash scripts/build.sh "$kind"
  echo "== ctest ($kind)"
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ctest --test-dir "build/$kind" --output-on-failure -j "$jobs" --timeout 600 || status=1
done
exit $status
