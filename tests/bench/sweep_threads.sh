#!/usr/bin/env bash
# A swept scenario on 1 and on N threads side by side in one run (issue 13: local sweeps use both
# cores): `omni3d run` with --threads 1, then --threads N, REPEAT times alternately, each timed by
# /usr/bin/time (wall, and CPU = user + system), and the two output folders compared byte for byte
# (diff -r; the script fails when they differ). Prints the median wall and CPU time of each, the
# speed-up of the medians, and the load before and after. Not part of ctest. With the kernel's
# autogroup scheduling (Debian's default) a session gets a fair share of the CPU against the
# other busy sessions, not of its threads: on a shared machine N threads then get no more CPU than
# one, and only a quiet machine shows the speed-up.
#
#   tests/bench/sweep_threads.sh [SCENARIO] [OUT_DIR]   # default: the 24-design study
#   env: OMNI3D_BUILD (default build/), THREADS (default: the number of cores), REPEAT (default 3)
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
build=${OMNI3D_BUILD:-$repo/build}
scenario=${1:-$repo/scenarios/design/design_study.yaml}
out=${2:-${TMPDIR:-/tmp}/omni3d_sweep_threads}
threads=${THREADS:-$(nproc)}
repeat=${REPEAT:-3}
omni3d="$build/apps/omni3d"
[[ -x "$omni3d" ]] || { echo "sweep_threads: build omni3d first ($omni3d missing)" >&2; exit 2; }
mkdir -p "$out"
times="$out/times.txt"
: >"$times"
echo "load before      $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min), $(nproc) cores"
for ((run = 1; run <= repeat; ++run)); do
  for t in 1 "$threads"; do
    /usr/bin/time -f "$t %e %U %S" -a -o "$times" \
      "$omni3d" run "$scenario" --out "$out/threads$t" --threads "$t" >/dev/null
  done
done
echo "load after       $(cut -d' ' -f1-3 /proc/loadavg)"
if [[ "$(cat /proc/sys/kernel/sched_autogroup_enabled 2>/dev/null)" == 1 ]] &&
  awk -v c="$(nproc)" '{ exit !($1 > c / 2) }' /proc/loadavg; then
  echo "note             autogroup scheduling is on and other sessions are busy: this session" \
    "gets its share of the cores whatever its thread count, so the wall times compare only on" \
    "a quiet machine"
fi
if ! diff -r "$out/threads1" "$out/threads$threads" >/dev/null; then
  echo "FAIL: the outputs of --threads 1 and --threads $threads differ (diff -r $out/threads1" \
    "$out/threads$threads)" >&2
  exit 1
fi
echo "outputs          the same bytes on 1 and $threads threads (diff -r)"
awk -v n="$threads" -v scenario="$(basename "$scenario")" '
  function median(a, k,   i, j, t) {
    for (i = 1; i <= k; ++i) for (j = i + 1; j <= k; ++j) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
    return k % 2 ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2
  }
  { c = ++count[$1]; wall[$1, c] = $2; cpu[$1, c] = $3 + $4 }
  END {
    order[1] = 1; order[2] = n
    for (o = 1; o <= 2; ++o) {
      t = order[o]; k = count[t]
      for (i = 1; i <= k; ++i) { w[i] = wall[t, i]; u[i] = cpu[t, i] }
      mw[t] = median(w, k); mc[t] = median(u, k)
      printf "%-16s wall %.2f s, CPU %.2f s (median of %d; walls", scenario " --threads " t, mw[t], mc[t], k
      for (i = 1; i <= k; ++i) printf " %.2f", wall[t, i]
      printf ")\n"
    }
    printf "speed-up         %.2fx wall (median --threads 1 / --threads %d), CPU ratio %.2f\n",
      mw[1] / mw[n], n, mc[n] / mc[1]
  }' "$times"
