#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the sanitizer configuration
# (-fsanitize=address,undefined, optimised as RelWithDebInfo) and runs every libzome/CLI test in it
# through CTest; then the whole suite again, with the studio's tests, in the release build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh asan
echo "== ctest (address + undefined-behaviour sanitizers)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build/asan --output-on-failure -j "$(nproc)" --timeout 900
# Then the whole suite once more in the release tree the main job uses (optimised code takes other
# floating-point paths than the sanitizer build; thresholds must hold in both), with Zome Studio
# (Qt host, OpenGL viewer, plugins, widgets), which is tested only here: the GL tests start their
# own Xvfb (xvfb-run -a, Mesa llvmpipe), the others run offscreen. The fuzzing run is not repeated.
bash scripts/build.sh release
echo "== ctest (release build, with Zome Studio)"
ctest --test-dir build/release --output-on-failure -j "$(nproc)" --timeout 900 -LE fuzz
