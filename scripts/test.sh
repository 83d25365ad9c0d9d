#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (unit, end-to-end and scenario checks): every
# package (scripts/setup.sh all) and every target, tests and benchmarks included.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh all
./scripts/build.sh all
ctest --test-dir build --output-on-failure -j "$(nproc)"
