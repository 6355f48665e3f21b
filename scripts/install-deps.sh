#!/usr/bin/env bash
# Installs the Debian packages Geodesic Patterns needs to build, test and run, for the Debian
# releases it knows: 12 (bookworm, FreeCAD 0.20.2), 13 (trixie, FreeCAD 1.0) and testing (forky,
# FreeCAD 1.1 on Qt 6). Says which release it found; on any other system it names what it needs
# and stops. Idempotent; quiet when all is present.
set -euo pipefail

# shellcheck disable=SC1091
. /etc/os-release 2>/dev/null || true
id="${ID:-unknown}"
codename="${VERSION_CODENAME:-}"
# testing carries no VERSION_ID; its codename is the next release's
case "$id:$codename" in
  debian:bookworm) release="Debian 12 (bookworm)" ;;
  debian:trixie) release="Debian 13 (trixie)" ;;
  debian:forky) release="Debian testing (forky)" ;;
  *) release="" ;;
esac

# the packages every release has under the same name
COMMON=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libopenmesh-dev libnlopt-cxx-dev libsuitesparse-dev libopenblas0-pthread pybind11-dev
  python3-dev python3-numpy
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
  libocct-data-exchange-dev libocct-ocaf-dev libocct-visualization-dev libtbb-dev
  libgtest-dev python3-pytest python3-ezdxf python3-mypy clang
  freecad fonts-dejavu-core poppler-utils xvfb xauth
)
# what differs: clang's sanitizer and libFuzzer runtimes (the version of the release's clang) and
# the translation template tool (pylupdate5 everywhere, so that every release writes the same file)
case "$codename" in
  bookworm) RELEASE_PKGS=(libclang-rt-14-dev pyqt5-dev-tools) ;;
  trixie) RELEASE_PKGS=(libclang-rt-19-dev pyqt5-dev-tools) ;;
  forky) RELEASE_PKGS=(libclang-rt-dev pyqt5-dev-tools) ;;
  *) RELEASE_PKGS=() ;;
esac

if [ -z "$release" ]; then
  echo "install-deps: this is ${PRETTY_NAME:-an unknown system}, not a Debian release this script knows" >&2
  echo "  (Debian 12 bookworm, 13 trixie or testing forky). Install by hand what the project needs:" >&2
  echo "  a C++17 compiler, CMake >= 3.16, Ninja, Eigen 3.3+, OpenMesh 8-11, NLopt (C++), SuiteSparse's" >&2
  echo "  CHOLMOD 5 or 7 with an OpenBLAS, pybind11 2.10+, OpenCASCADE 7.6-7.9 (foundation, modeling," >&2
  echo "  data exchange, OCAF, visualization) with TBB, GoogleTest, FreeCAD 0.20.2-1.1 with its" >&2
  echo "  Python's numpy, pytest and ezdxf, clang with its sanitizer runtimes, Xvfb, xauth and poppler-utils;" >&2
  echo "  then build with: cmake -S . -B build -G Ninja && cmake --build build" >&2
  exit 2
fi

PKGS=("${COMMON[@]}" "${RELEASE_PKGS[@]}")
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: $release: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
APT_OPTS=(-q)
# testing's Release file from a dated snapshot mirror is past its Valid-Until
[ "$codename" = forky ] && APT_OPTS+=(-o Acquire::Check-Valid-Until=false)
$SUDO apt-get "${APT_OPTS[@]}" update -qq
$SUDO apt-get "${APT_OPTS[@]}" install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
