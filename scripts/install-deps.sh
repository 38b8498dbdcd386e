#!/usr/bin/env bash
# Installs the Debian 12 packages dualcrane builds and tests with. Idempotent: when every
# package is already installed it touches nothing and needs no network.
set -euo pipefail
cd "$(dirname "$0")/.."
log_prefix=install-deps
source scripts/lib.sh
packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libeigen3-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libboost-dev libboost-system-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libmodbus-dev socat
  qt6-base-dev qt6-base-dev-tools qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  qt6-translations-l10n libqcustomplot-dev libgl-dev xvfb xauth fonts-wqy-microhei
  poppler-utils
  dpkg-dev file
)
install_missing "${packages[@]}"
