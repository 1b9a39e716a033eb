#!/usr/bin/env bash
# Installs what ovoid needs to build and test on Debian 12 (bookworm).
# chromium and libpng-dev serve only the test of the HTML report.
set -euo pipefail
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  cmake make g++ libeigen3-dev libboost-dev libboost-filesystem-dev libboost-program-options-dev \
  libspdlog-dev libgtest-dev nlohmann-json3-dev libpng-dev chromium >/dev/null
echo "ovoid dependencies installed"
