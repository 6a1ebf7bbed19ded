#!/usr/bin/env bash
# Installs everything Plumb needs on a fresh Debian 12 machine (run as root), then the npm
# package web-ifc for the IFC reader and, for the BCF tests, two web BCF readers. Safe to run
# again: it installs only what is missing.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang-format clang-tidy
  # headset engine
  libeigen3-dev libtbb-dev libnanoflann-dev nlohmann-json3-dev
  # desktop engine
  libembree-dev libassimp-dev libopencv-dev
  # app (Qt 5, VTK 9 built against Qt 5; VTK's CMake config needs MPI headers)
  qtbase5-dev qttools5-dev qttools5-dev-tools libqt5svg5-dev libvtk9-dev libvtk9-qt-dev
  libopenmpi-dev libmicrohttpd-dev libcpp-httplib-dev libssl-dev libgl1-mesa-dri
  # reports: BCF archives (zip), fonts for headless PDF rendering
  libminizip-dev fonts-dejavu-core
  # tests, references and peers
  libgtest-dev libgmock-dev libbenchmark-dev libpcl-dev python3-open3d cloudcompare
  xvfb xauth poppler-utils libxml2-utils unzip time curl
  # the headset engine cross-built for ARM64, its tests run under emulation (preset arm64)
  g++-aarch64-linux-gnu qemu-user libtbb-dev:arm64 libgtest-dev:arm64
)

# The arm64 libraries come from Debian's multiarch packages.
if ! dpkg --print-foreign-architectures | grep -qx arm64; then
  echo "setup: adding the arm64 architecture"
  dpkg --add-architecture arm64
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  missing+=(nodejs npm)
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# web-ifc (IFC2x3 and IFC4 geometry), pinned by package-lock.json.
ifc="$root/engine/desktop/import/ifc"
if [ ! -f "$ifc/node_modules/web-ifc/package.json" ] || [ "$ifc/package-lock.json" -nt "$ifc/node_modules" ]; then
  echo "setup: installing web-ifc (npm ci)"
  (cd "$ifc" && npm ci --no-audit --no-fund --loglevel=error)
  touch "$ifc/node_modules"
fi
# The BCF readers web tools are built on, for the BCF tests (tests/app/report/bcf-readers).
readers="$root/tests/app/report/bcf-readers"
if [ ! -f "$readers/node_modules/@thatopen/components/package.json" ] ||
  [ "$readers/package-lock.json" -nt "$readers/node_modules" ]; then
  echo "setup: installing the BCF readers (npm ci)"
  (cd "$readers" && npm ci --no-audit --no-fund --loglevel=error)
  touch "$readers/node_modules"
fi
echo "setup: done"
