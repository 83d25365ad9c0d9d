#!/usr/bin/env bash
# Runs a swept scenario on Slurm: a job array with one task per swept variant (each runs
# `omni3d run S --variant-cache C --only-variant $SLURM_ARRAY_TASK_ID`), then a merge job, held
# until every task succeeded (--dependency=afterok), that writes OUT/<scenario>/ from the cache:
# the same bytes as `omni3d run S --out OUT`.
#
#   scripts/slurm_sweep.sh SCENARIO.yaml OUT [--partition P] [--wait] [--cache DIR]
#                          [--omni3d BIN] [-- EXTRA RUN FLAGS]
#
# Prints "array <id> <N tasks>" and "merge <id>". --wait blocks until the merge job ended and
# exits non-zero unless it completed. The cache defaults to OUT.variant-cache (beside OUT, so
# that OUT stays a folder that omni3d writes); task logs go to CACHE/logs/. Flags after `--`
# (e.g. --set K=V) go to every omni3d run. Paths are made absolute: the jobs run anywhere.
set -euo pipefail
usage() { echo "usage: slurm_sweep.sh SCENARIO OUT [--partition P] [--wait] [--cache DIR] [--omni3d BIN] [-- FLAGS]" >&2; exit 2; }
[ $# -ge 2 ] || usage
scenario=$(realpath "$1")
out=$(realpath -m "$2")
shift 2
omni3d=$(realpath -m "$(dirname "$0")/../build/apps/omni3d")
cache="" partition=() wait=0 extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --partition) partition=(--partition "${2:?}"); shift 2 ;;
    --wait) wait=1; shift ;;
    --cache) cache=$(realpath -m "${2:?}"); shift 2 ;;
    --omni3d) omni3d=$(realpath "${2:?}"); shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) usage ;;
  esac
done
[ -n "$cache" ] || cache="$out.variant-cache"
[ -x "$omni3d" ] || { echo "slurm_sweep.sh: no omni3d at $omni3d (build it, or --omni3d BIN)" >&2; exit 2; }

# The variant list validates the scenario here, before anything is submitted.
n=$("$omni3d" run "$scenario" --list-variants "${extra[@]}" | wc -l)
[ "$n" -gt 0 ] || { echo "slurm_sweep.sh: $scenario has no swept stage" >&2; exit 2; }
mkdir -p "$cache/logs"
q() { printf '%q ' "$@"; }
task=$(q "$omni3d" run "$scenario" --variant-cache "$cache" --threads 1 "${extra[@]}")
array=$(sbatch --parsable "${partition[@]}" --job-name=omni3d-sweep --array="0-$((n - 1))" \
  --cpus-per-task=1 --output="$cache/logs/task_%A_%a.log" \
  --wrap "$task --only-variant \$SLURM_ARRAY_TASK_ID")
array=${array%%;*}
merge_cmd=$(q "$omni3d" run "$scenario" --variant-cache "$cache" --out "$out" "${extra[@]}")
merge=$(sbatch --parsable "${partition[@]}" --job-name=omni3d-merge \
  --dependency="afterok:$array" --kill-on-invalid-dep=yes --cpus-per-task=2 \
  --output="$cache/logs/merge_%j.log" --wrap "$merge_cmd")
merge=${merge%%;*}
echo "array $array $n"
echo "merge $merge"
[ "$wait" = 1 ] || exit 0

unknown=0
while :; do
  state=$(scontrol show job "$merge" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2 || true)
  case "$state" in
    COMPLETED) exit 0 ;;
    PENDING | RUNNING | CONFIGURING | COMPLETING) sleep 0.5 ;;
    "") # a job that Slurm no longer knows (purged after MinJobAge)
      unknown=$((unknown + 1))
      [ "$unknown" -lt 20 ] || { echo "slurm_sweep.sh: Slurm does not know job $merge" >&2; exit 1; }
      sleep 0.5 ;;
    *) echo "slurm_sweep.sh: merge job $merge ended $state (logs in $cache/logs/)" >&2; exit 1 ;;
  esac
done
