#!/usr/bin/env bash
# Configures and builds omni3d in build/ (Release). OMNI3D_WERROR=ON makes warnings errors; when it
# is unset the previous setting stays, so the test and reproduce commands share one build.
set -euo pipefail
cd "$(dirname "$0")/.."
args=(-S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release)
if [ -n "${OMNI3D_WERROR:-}" ]; then args+=(-DOMNI3D_WERROR="${OMNI3D_WERROR}"); fi
cmake "${args[@]}" >/dev/null
cmake --build build -j "$(nproc)"
