#!/usr/bin/env bash
# Installs the Debian 12 packages dkgrasp needs, and nothing when they are all present.
# Usage: scripts/setup.sh [fuzz]   (as root, or with sudo available); `fuzz` adds what
# scripts/fuzz.sh needs (clang with libFuzzer and OpenMP), which the default build does not.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config python3
  libeigen3-dev libassimp-dev libembree-dev libnanoflann-dev
  libqhull-dev nlohmann-json3-dev libcli11-dev googletest libgtest-dev libbenchmark-dev
  # Off-screen GL: OSMesa (Mesa <= 25.0) and EGL surfaceless with Mesa's llvmpipe.
  libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  # Images and video without Qt: libopencv-dev would drag in Qt5 and VTK (~1 GB).
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  libwebp-dev libfreetype-dev fonts-dejavu-core libpng-dev
  # The report pages are tested in a real browser (tests/app/report/report_browser_test.cpp).
  chromium
)
if [ "${1:-}" = fuzz ]; then
  packages+=(clang-14 libclang-rt-14-dev libomp-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
sudo_cmd=""
if [ "$(id -u)" -ne 0 ]; then sudo_cmd="sudo"; fi
$sudo_cmd apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
