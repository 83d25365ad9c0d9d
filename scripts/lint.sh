#!/usr/bin/env bash
# Style checks. With no argument: clang-format over every tracked C++ file (fails on the first
# difference; CI runs this). With --tidy [FILE...]: clang-tidy (.clang-tidy, warnings are errors)
# on the given sources, or on every non-test source: about 20 s of CPU per file, so not in CI.
#
#   scripts/lint.sh                        # format check
#   scripts/lint.sh --fix                  # reformat in place
#   scripts/lint.sh --tidy estimator/geometry/src/essential.cpp
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t sources < <(git ls-files '*.cpp' '*.h')
case "${1:-}" in
  "")
    clang-format --dry-run --Werror "${sources[@]}"
    echo "lint: ${#sources[@]} files formatted as .clang-format says" ;;
  --fix)
    clang-format -i "${sources[@]}" ;;
  --tidy)
    shift
    [[ -f build/compile_commands.json ]] || { echo "lint: build first (scripts/build.sh)" >&2; exit 2; }
    if [[ $# -eq 0 ]]; then mapfile -t files < <(git ls-files '*.cpp' | grep -v '^tests/'); else files=("$@"); fi
    printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 1 \
      clang-tidy -p build --quiet --extra-arg=-Wno-unknown-warning-option ;;
  *)
    echo "usage: scripts/lint.sh [--fix | --tidy [FILE...]]" >&2; exit 2 ;;
esac
