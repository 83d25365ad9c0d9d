#!/usr/bin/env bash
# Installs the build tree BUILD into BUILD/install_tree, then configures, builds and runs the
# consumer project against it alone (CMAKE_PREFIX_PATH = the install tree, not the build).
#   build_consumer.sh BUILD CONSUMER_SOURCE
set -euo pipefail
build=$1 consumer=$2
prefix=$build/install_tree
rm -rf "$prefix" "$build/consumer_build"
cmake --install "$build" --prefix "$prefix" >/dev/null
test -f "$prefix/lib/cmake/omni3d/omni3dConfig.cmake"
test -f "$prefix/include/omni3d/model/unified_camera.h"
cmake -S "$consumer" -B "$build/consumer_build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$build/consumer_build"
"$build/consumer_build/project_point"
