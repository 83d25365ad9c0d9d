#!/usr/bin/env bash
# Configures and builds omni3d in build/ (Release). OMNI3D_WERROR=ON makes warnings errors.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DOMNI3D_WERROR="${OMNI3D_WERROR:-OFF}" >/dev/null
cmake --build build -j "$jobs"
