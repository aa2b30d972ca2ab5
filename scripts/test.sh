#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the sanitizer configuration
# (-fsanitize=address,undefined, optimised as RelWithDebInfo) and runs every test in it through CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh asan
echo "== ctest (address + undefined-behaviour sanitizers)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build/asan --output-on-failure -j "$(nproc)" --timeout 900
