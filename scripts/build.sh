#!/usr/bin/env bash
# Configures and builds one build tree: scripts/build.sh [release|asan]  (default: release).
set -euo pipefail
cd "$(dirname "$0")/.."
kind="${1:-release}"
case "$kind" in
  release) dir=build/release; flags=(-DCMAKE_BUILD_TYPE=Release) ;;
  # optimised: the end-to-end tests must stay fast. The Qt studio is tested in the release tree
  # (docs/studio.md, "Tests"), so the sanitizer tree builds libzome, the CLI and their tests only.
  asan)    dir=build/asan;    flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DZOME_SANITIZE=ON -DZOME_BUILD_GUI=OFF) ;;
  *) echo "build.sh: unknown build kind '$kind' (release or asan)" >&2; exit 2 ;;
esac
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
# ccache (when installed) makes rebuilds and fresh clones on this machine cheap; base_dir lets
# clones in other folders share its cache.
if command -v ccache >/dev/null; then
  flags+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
fi
if [ ! -f "$dir/CMakeCache.txt" ]; then
  cmake -S . -B "$dir" "${generator[@]}" "${flags[@]}" >/dev/null
else
  cmake -S . -B "$dir" "${flags[@]}" >/dev/null  # keeps an older tree's flags in step with this script
fi
cmake --build "$dir" --parallel "$(nproc)"
