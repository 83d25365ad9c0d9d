#!/usr/bin/env bash
# The threaded code under ThreadSanitizer, in build-tsan/ (clang-14, -fsanitize=thread, -O1 with
# line tables): the tests of what runs on several threads at once (ConfigNode reads, a sweep's
# variants on --threads 2, images detected in parallel), halting on the first report. The
# libraries from Debian (yaml-cpp, OpenCV, Ceres, Embree) are not instrumented.
#
#   scripts/tsan.sh              # build the test binaries below and run their threaded tests
#   scripts/tsan.sh --configure  # only configure build-tsan/
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_CXX_COMPILER=clang++-14 \
  -DOMNI3D_TSAN=ON -DOMNI3D_BUILD_BENCH=OFF >/dev/null
[ "${1:-}" = --configure ] && exit 0
# io_tests first: it needs only omni3d_io, runner_tests nearly every library.
cmake --build build-tsan -j "${JOBS:-$(nproc)}" --target io_tests
cmake --build build-tsan -j "${JOBS:-$(nproc)}" --target runner_tests omni3d
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1"
build-tsan/tests/io/io_tests --gtest_filter='ConfigThreads.*:ParallelIndex.*'
build-tsan/tests/runner/runner_tests --gtest_filter='*Threads*:*Parallel*'
