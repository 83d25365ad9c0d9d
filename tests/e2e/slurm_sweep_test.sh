#!/usr/bin/env bash
# A swept scenario through a private single-node Slurm (scripts/slurm_local.sh) gives the same
# bytes as a local run: `diff -r` of the two output folders is empty. Exit 77 (ctest: skipped)
# with a message when the daemons cannot start here.
#
#   tests/e2e/slurm_sweep_test.sh OMNI3D SCENARIO
set -euo pipefail
omni3d=$(realpath "$1")
scenario=$(realpath "$2")
scripts=$(cd "$(dirname "$0")/../../scripts" && pwd)
tmp=$(mktemp -d /tmp/omni3d_slurm_test.XXXXXX)
trap '"$scripts/slurm_local.sh" stop "$tmp/slurm"; rm -rf "$tmp"' EXIT
status=0
"$scripts/slurm_local.sh" start "$tmp/slurm" || status=$?
[ "$status" = 0 ] || exit "$status"
export SLURM_CONF="$tmp/slurm/slurm.conf"

"$omni3d" run "$scenario" --out "$tmp/local"
"$scripts/slurm_sweep.sh" "$scenario" "$tmp/slurm_out" --wait --omni3d "$omni3d" --partition local
if ! diff -r "$tmp/local" "$tmp/slurm_out"; then
  echo "FAIL: the merged Slurm output differs from the local run" >&2
  exit 1
fi
echo "PASS: $(ls "$tmp/slurm_out.variant-cache/logs" | grep -c task_) Slurm tasks merged into the same bytes as the local run"
