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
# intercept_tls_get_addr=0: up to LLVM 16 the runtime's __tls_get_addr interceptor takes a dynamic
# TLS block whose start lies sizeof(Glibc_2_19_tls_header) past a page boundary for a pre-2.25 glibc
# header and reads the two words before it as the block's bounds; LeakSanitizer's tracer then dies on
# signal 11 at exit (a malloc'd block lands there by chance: it came with the OpenImageIO module's
# 261 libraries, io/src/oiio_module.cpp). glibc 2.36 has no such header.
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:strict_string_checks=1:check_initialization_order=1:intercept_tls_get_addr=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# Leaks inside Debian's libraries, each explained in the file.
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
# Left out by time (tests/fuzz/README.md has the measured times): e2e.* run the paper's scenarios
# on 1024 x 1024 renders and CliStereo.* stereo-calibrate them (minutes each under the
# sanitizers); the kill tests (KillTest, KillCapture, Sequence.AKill...: about 6 of the 11
# minutes, the same code paths as the tests that run, killed) run in the Release suite. The one
# end-to-end scenario that runs is mirror_fidelity. cli_stereo.inputs (the small render the
# command-line tests share, ~15 s) runs: without it ctest skips the tests that need it.
# Also left out: the browser checks (Chromium loads reports; no omni3d code runs), the walkthrough
# (a render and a SLAM run as e2e's), the calibration reports' command lines (CliStereo's
# stereo-calibrate) and the output-against-input property test (72 runs of the command line; the
# other CliInputs cases run).
SLOW='^e2e[.]|^CliStereo[.]|^report[.]browser_|KillTest[.]|^KillCapture[.]|^Sequence[.]AKill'
SLOW+='|^walkthrough[.]|^calib_report[.]cli_reports$|^CliInputs[.]NoOutputOfAnyCommand'
# Two wide-angle renders, a stereo calibration and a SLAM run (about 8 s of CPU in Release).
SLOW+='|^CliWideAngle[.]'
SLOW+='|^cli_slam_map[.]|^CliSlamMap[.]'
SLOW+='|^install[.]runs_from_prefix$'
# The physical model's noise-free calibration with a and b free (0.6-0.9 s of test in Release
# plus the binary's 1 s start under load: 35 iterations, 20 of them creeping along the valley
# where the principal point, the tilt and k1, k2 trade) and five refused command lines (4 s).
SLOW+='|^PhysicalCalibration[.]NoiseFree|^PhysicalCalibration[.]WithoutTheRim|^CliPhysical[.]BadFlags'
# A 1024 x 1024 stereo render and four stereo calibrations (about 14 s of CPU in Release).
SLOW+='|^stereo[.]unseen_mirror_default$'
# The longest runs under ASan of paths that shorter tests here cover too (ASan seconds of the cold
# .ci/run of 41afd85): the two live calibrations that calibrate (21 and 25 s: calibration and the
# pacer, covered by the Calibration and Replay tests; the live flag, signal and view-limit tests
# still run), a capture through SLAM and a realtime replay (15 and 21 s: the SLAM tests), and the
# progress line when stderr is a file (25 s). All run in the Release suite.
SLOW+='|^LiveCalibration[.]KeepsViewsThatAddSomething|^LiveCalibration[.]RealtimeReplayOfASequence'
SLOW+='|^Capture[.]RoundTripThroughSlam|^Replay[.]RealtimeTracksTheFrames'
SLOW+='|^CliProgress[.]NothingWhenStderrIsAFileOrWithQuiet$'
# Issue 28's old spellings through the command line: two export-pov runs and two SLAM runs
# (5.8 s in Release).
SLOW+='|^CliBadInput[.]OldSpellingsOfRenamedFlagsAndFiles'
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -E "$SLOW"
ctest --test-dir build-asan --output-on-failure -R '^e2e[.]mirror_fidelity$'
