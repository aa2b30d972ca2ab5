#!/usr/bin/env bash
# Installs the Debian 12 packages libzome needs (idempotent; run as root). Nothing else is fetched.
set -euo pipefail
PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache
  libopenmesh-dev libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev libboost-dev nlohmann-json3-dev
  qtbase5-dev qtdeclarative5-dev libqt5opengl5-dev libglew-dev
  libgtest-dev libgmock-dev
  xvfb xauth x11-utils imagemagick libgl1-mesa-dri libglx-mesa0
  clang time python3
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
