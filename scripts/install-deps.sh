#!/usr/bin/env bash
# Installs the Debian 12 packages Geodesic Patterns needs. Idempotent; quiet when all is present.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libopenmesh-dev libnlopt-cxx-dev libsuitesparse-dev libopenblas0-pthread pybind11-dev python3-dev python3-numpy
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev libocct-ocaf-dev libocct-visualization-dev libtbb-dev
  libgtest-dev python3-pytest python3-ezdxf clang libclang-rt-14-dev
  freecad fonts-dejavu-core poppler-utils xvfb xauth pyqt5-dev-tools
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
