#!/usr/bin/env bash
# Configures and builds omni3d in build/ (Release, Ninja). `build.sh main` builds only the omni3d
# command line (what scripts/reproduce.sh runs); a first configure of build/ then leaves the tests
# and benchmarks out, so that it needs none of their packages. `build.sh all` (the default, what
# scripts/test.sh runs) configures them in and builds every target. The two share build/: the
# libraries and omni3d are built once, and `main` after `all` keeps the tests configured (and
# rebuilds nothing). OMNI3D_WERROR=ON makes warnings errors, and OMNI3D_UNITY=ON compiles the
# libraries as unity files (.ci/run sets both); when one is unset its previous setting stays.
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
dir=${OMNI3D_BUILD_DIR:-build}  # another folder for a second configuration (.ci/run)
args=(-S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release)
if [ -n "${OMNI3D_WERROR:-}" ]; then args+=(-DOMNI3D_WERROR="${OMNI3D_WERROR}"); fi
if [ -n "${OMNI3D_UNITY:-}" ]; then args+=(-DOMNI3D_UNITY="${OMNI3D_UNITY}"); fi
case "$what" in
  main)
    # A fresh build/ also compiles the libraries as unity files (OMNI3D_UNITY): 8 sources a
    # compiler run, so the headers they share (Eigen, OpenCV, Ceres, json) are parsed once.
    [ -f "$dir/CMakeCache.txt" ] ||
      args+=(-DOMNI3D_BUILD_TESTS=OFF -DOMNI3D_BUILD_BENCH=OFF -DOMNI3D_UNITY=ON)
    targets=(--target omni3d)
    # ccache's depend mode: a miss (every file, on a fresh machine) runs only the compiler, not
    # also the preprocessor; 0.3 s less CPU a file. CCACHE_DEPEND=false turns it off.
    export CCACHE_DEPEND=${CCACHE_DEPEND:-true}
    ;;
  all)
    args+=(-DOMNI3D_BUILD_TESTS=ON -DOMNI3D_BUILD_BENCH=ON)
    targets=()
    ;;
  *)
    echo "usage: build.sh [main|all]" >&2
    exit 2
    ;;
esac
cmake "${args[@]}" >/dev/null
cmake --build "$dir" -j "$(nproc)" "${targets[@]}"
