#!/usr/bin/env bash
# Times the main job as a newcomer meets it (issue 27): a fresh clone of this repository's HEAD
# (commit first: uncommitted changes are not in it), an empty ccache, then ./scripts/reproduce.sh
# (set-up, build of the omni3d target, every scenario of scenarios/paper/ with --check, the
# report). Prints the wall and CPU time (user + sys) of each phase and the load average sampled
# during it: on a machine shared with other jobs the wall clock is inflated, CPU time is not.
#
#   scripts/time_main_job.sh [CLONE_DIR]      # default /tmp/omni3d-main-job (replaced)
#
# Writes CLONE_DIR.timing/: setup.txt, build.txt, run.txt (/usr/bin/time -v of each phase),
# load.txt (uptime every 10 s) and run.log (the run's progress: per-stage wall and CPU times).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
clone=${1:-/tmp/omni3d-main-job}
timing="$clone.timing"
rm -rf "$clone" "$timing"
mkdir -p "$timing"
git clone -q "$repo" "$clone"
CCACHE_DIR=$(mktemp -d)
export CCACHE_DIR
(while :; do uptime >>"$timing/load.txt"; sleep 10; done) &
sampler=$!
trap 'kill "$sampler" 2>/dev/null || true; rm -rf "$CCACHE_DIR"' EXIT
cd "$clone"
phase() {  # NAME COMMAND...: the command under /usr/bin/time -v into $timing/NAME.txt
  local name=$1
  shift
  echo "$(date +%s) start $name" >>"$timing/load.txt"
  /usr/bin/time -v -o "$timing/$name.txt" "$@"
  echo "$(date +%s) end $name" >>"$timing/load.txt"
}
# The three phases of scripts/reproduce.sh, run as it runs them. Its last step, the browser check
# of the report, runs only where the test packages are installed (not on a fresh machine): left
# out here.
phase setup ./scripts/setup.sh main
phase build ./scripts/build.sh main
status=0
# script(1) gives the run a terminal, so that it prints its per-stage times.
phase run script -qefc "./build/apps/omni3d run scenarios/paper --out out/paper --check --print" \
  "$timing/run.log" >/dev/null || status=$?
kill "$sampler" 2>/dev/null || true
summary() {  # NAME: wall, CPU, mean 1-minute load average between its start and end
  local f="$timing/$1.txt" wall user sys load
  wall=$(awk -F': ' '/Elapsed/ {print $2}' "$f")
  user=$(awk -F': ' '/User time/ {print $2}' "$f")
  sys=$(awk -F': ' '/System time/ {print $2}' "$f")
  load=$(awk -v n="$1" '$3 == n && $2 == "start" {on = 1; next} $3 == n && $2 == "end" {on = 0}
    on && /load average/ {sub(/.*load average: /, ""); split($0, l, ", "); s += l[1]; k++}
    END {if (k) printf "%.1f", s / k; else print "-"}' "$timing/load.txt")
  printf '%-6s wall %9s  CPU %7.1f s (user %s + sys %s)  mean load %s\n' "$1" "$wall" \
    "$(awk -v u="$user" -v s="$sys" 'BEGIN {print u + s}')" "$user" "$sys" "$load"
}
echo "time_main_job: $(nproc) cores, clone $clone at $(git -C "$clone" rev-parse --short HEAD)"
for p in setup build run; do summary "$p"; done
echo "time_main_job: omni3d run exited with $status; per-stage times in $timing/run.log"
exit "$status"
