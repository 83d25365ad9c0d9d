#!/usr/bin/env bash
# Sets up, builds and runs the main job: every scenario under scenarios/paper/, the report under
# out/paper/, and its tables printed.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
./build/apps/omni3d run scenarios/paper --out out/paper --print
