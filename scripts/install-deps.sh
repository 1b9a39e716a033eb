#!/usr/bin/env bash
# Installs what ovoid needs to build and test on Debian 12 (bookworm).
# chromium and libpng-dev serve only the test of the HTML report. petsc-dev
# (PETSc 3.18 with OpenMPI and hypre) solves the fvm pressure equation; found
# through pkg-config; not needed with cmake -DOVOID_MPI=OFF. openmpi-bin
# brings mpirun.
set -euo pipefail
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  cmake make g++ libeigen3-dev libboost-dev libboost-filesystem-dev libboost-program-options-dev \
  libspdlog-dev libgtest-dev nlohmann-json3-dev libpng-dev chromium \
  petsc-dev pkg-config openmpi-bin >/dev/null
echo "ovoid dependencies installed"
