#!/usr/bin/env bash
# Fuzzes every loader of user files (tests/fuzz/README.md). Builds build-fuzz/ (clang-14,
# libFuzzer, ASan and UBSan; only the fuzzing executable and the libraries it links), then runs
# each target (one per folder of tests/fuzz/corpus/) for SECONDS:
#
#   scripts/fuzz.sh [SECONDS [TARGET...]]        # default 15 s, every target
#
# Fails on any crash, sanitizer report, timeout (an input that takes > 10 s) or allocation over
# 2 GB; the input that did it is in build-fuzz/artifacts/TARGET/, the log in build-fuzz/logs/.
# New inputs found go to build-fuzz/corpus/TARGET/ (the seed corpus in the repo is not written).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-15}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for dir in tests/fuzz/corpus/*/; do targets+=("$(basename "$dir")"); done
fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_CXX_COMPILER=clang++-14 \
  -DOMNI3D_FUZZ=ON -DOMNI3D_BUILD_TESTS=OFF -DOMNI3D_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target omni3d_fuzz
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:check_initialization_order=1
export UBSAN_OPTIONS=print_stacktrace=1
status=0
for target in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$target" "build-fuzz/artifacts/$target" build-fuzz/logs
  log="build-fuzz/logs/$target.log"
  dict=()
  [ "$target" = image ] || dict=(-dict=tests/fuzz/yaml.dict)
  if build-fuzz/tests/fuzz/omni3d_fuzz --target="$target" -max_total_time="$seconds" \
      -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "${dict[@]}" \
      -artifact_prefix="build-fuzz/artifacts/$target/" \
      "build-fuzz/corpus/$target" "tests/fuzz/corpus/$target" >"$log" 2>&1; then
    result=ok
  else
    result="FAILED (see $log)"
    status=1
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  printf 'fuzz %-16s %10s executions in %s s: %s\n' "$target" "${execs:-?}" "$seconds" "$result"
done
exit $status
