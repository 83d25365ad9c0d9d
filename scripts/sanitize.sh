#!/usr/bin/env bash
# The checking build (tests/fuzz/README.md) in build-asan/: clang-14 with AddressSanitizer (leak
# checks on) and UndefinedBehaviorSanitizer, halting on the first report, and libFuzzer's coverage
# instrumentation (scripts/fuzz.sh fuzzes in the same build), at -O1 with line tables.
#
#   scripts/sanitize.sh              # build the tests and the command line, run the suite below
#   scripts/sanitize.sh --configure  # only configure build-asan/ (scripts/fuzz.sh does this)
#
# Builds only what it runs (every GoogleTest binary, the fuzz replayer, the command line; no
# benchmarks) and runs every ctest test except the slow ones (SLOW below, measured in
# tests/fuzz/README.md), and one end-to-end scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_CXX_COMPILER=clang++-14 \
  -DOMNI3D_SANITIZE=ON -DOMNI3D_FUZZ=ON -DOMNI3D_BUILD_BENCH=OFF >/dev/null
[ "${1:-}" = --configure ] && exit 0
cmake --build build-asan -j "$(nproc)" --target omni3d_unit_tests omni3d
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:strict_string_checks=1:check_initialization_order=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# Leaks inside Debian's libraries, each explained in the file.
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
# e2e.* and cli_stereo.* run the command line on renders (minutes under the sanitizers); the one
# end-to-end scenario that runs is mirror_fidelity.
SLOW='^e2e[.]|^cli_stereo|^CliStereo[.]|^report[.]browser_e2e_reports$'
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -E "$SLOW"
ctest --test-dir build-asan --output-on-failure -R '^e2e[.]mirror_fidelity$'
