#!/usr/bin/env bash
# Installs the Debian 12 packages ChiroTrack builds and tests with, if any are missing.
# Idempotent: a machine that has them all is left alone (no apt-get call at all).
# Runs as root, or through sudo when not root.
set -euo pipefail

packages=(
  # toolchain
  g++ make cmake ninja-build ccache pkg-config
  # core libraries (see docs/platform.md and docs/architecture.md)
  libeigen3-dev libopencv-dev nlohmann-json3-dev libtomlplusplus-dev libcli11-dev libfmt-dev liblbfgspp-dev libsqlite3-dev
  libceres-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  # the workbench (Qt 6 only: never Qt 5, see docs/platform.md)
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-svg-dev fonts-dejavu-core
  # the 3D views: VTK without its Qt module (never libvtk9-qt-dev, built for Qt 5)
  libvtk9-dev
  # tests and benchmarks; xvfb runs the GUI tests and --screenshot without a display
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
