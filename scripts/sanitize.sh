#!/usr/bin/env bash
# The sanitizer build (tests/fuzz/README.md): AddressSanitizer with leak checks and
# UndefinedBehaviorSanitizer, halting on the first report, in build-asan/ (-O1, line tables).
# Builds only what it runs (the unit tests, the fuzz replayer, the command line; no benchmarks)
# and runs the unit tests, the replay of every fuzz corpus and one end-to-end scenario, minus the
# tests too slow under the sanitizers (SLOW below, measured in tests/fuzz/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DOMNI3D_SANITIZE=ON -DOMNI3D_BUILD_BENCH=OFF \
  >/dev/null
cmake --build build-asan -j "$(nproc)" --target omni3d_unit_tests omni3d
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:strict_string_checks=1:check_initialization_order=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# The e2e scenario: mirror_fidelity. Everything outside e2e.* and cli_stereo.* is a unit test.
SLOW='^e2e[.]|^cli_stereo'
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -E "$SLOW"
ctest --test-dir build-asan --output-on-failure -R '^e2e[.]mirror_fidelity$'
