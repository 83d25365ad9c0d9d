#!/usr/bin/env bash
# Fuzzes every loader of user files (tests/fuzz/README.md). Builds the fuzzing executable in the
# checking build build-asan/ (clang-14, libFuzzer, ASan and UBSan, see scripts/sanitize.sh; only
# omni3d_fuzz and the libraries it links), then runs each target (one per folder of
# tests/fuzz/corpus/) for SECONDS:
#
#   scripts/fuzz.sh [SECONDS [TARGET...]]        # default 15 s, every target
#   FUZZ_RUNS=100000 scripts/fuzz.sh 3600         # each target until 10^5 runs (or the time)
#   FUZZ_SEED=1 FUZZ_RUNS=10000 scripts/fuzz.sh 10 # .ci/run: the same inputs on every run
#
# Fails on any crash, sanitizer report, timeout (an input that takes > 10 s) or allocation over
# 2 GB; the input that did it is in build-asan/fuzz/artifacts/TARGET/, the log in build-asan/fuzz/logs/.
# New inputs found go to build-asan/fuzz/corpus/TARGET/ (the seed corpus in the repo is not written).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-15}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for dir in tests/fuzz/corpus/*/; do targets+=("$(basename "$dir")"); done
fi
./scripts/sanitize.sh --configure
cmake --build build-asan -j "$(nproc)" --target omni3d_fuzz
# intercept_tls_get_addr=0: as scripts/sanitize.sh (LeakSanitizer's tracer and dynamic TLS).
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:check_initialization_order=1:intercept_tls_get_addr=0
export UBSAN_OPTIONS=print_stacktrace=1
# Leaks inside Debian's libraries, each explained in the file.
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
status=0
for target in "${targets[@]}"; do
  mkdir -p "build-asan/fuzz/corpus/$target" "build-asan/fuzz/artifacts/$target" build-asan/fuzz/logs
  log="build-asan/fuzz/logs/$target.log"
  dict=()
  case $target in
    image | sequence_index) ;;
    baseline | variant_result) dict=(-dict=tests/fuzz/json.dict) ;;
    *) dict=(-dict=tests/fuzz/yaml.dict) ;;
  esac
  runs=()
  [ -z "${FUZZ_RUNS:-}" ] || runs=(-runs="$FUZZ_RUNS")
  [ -z "${FUZZ_SEED:-}" ] || runs+=(-seed="$FUZZ_SEED")
  start=$SECONDS
  if build-asan/tests/fuzz/omni3d_fuzz --target="$target" -max_total_time="$seconds" "${runs[@]}" \
      -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "${dict[@]}" \
      -artifact_prefix="build-asan/fuzz/artifacts/$target/" \
      "build-asan/fuzz/corpus/$target" "tests/fuzz/corpus/$target" >"$log" 2>&1; then
    result=ok
  else
    result="FAILED (see $log)"
    status=1
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  printf 'fuzz %-16s %10s executions in %4d s: %s\n' "$target" "${execs:-?}" \
    $((SECONDS - start)) "$result"
done
exit $status
