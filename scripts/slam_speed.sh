#!/bin/sh
# The end-to-end speed of `omni3d slam` (issue 23 part 7), two builds compared on one sequence:
#   scripts/slam_speed.sh OLD_OMNI3D NEW_OMNI3D SEQUENCE RUNS [SLAM FLAGS...]
# (outputs in $SLAM_SPEED_OUT, default /tmp/slam_speed/{old,new}).
# Runs OLD and NEW alternately, RUNS times each (the machine's load then weighs on both alike),
# and prints per run the wall clock, the CPU (user + system) and the load average before it;
# then whether NEW's outputs (trajectory.tum, map.ply, summary.json, frames.csv) are OLD's bytes.
# On a machine shared with other work, prefix the command with `chrt -r 1` (a real-time
# priority, as root): the runs then get the cores as on a quiet machine, less the kernel's
# real-time throttling (5 % of each second by default), so the wall clock is an upper bound.
set -eu
old=$1 new=$2 seq=$3 runs=$4
out=${SLAM_SPEED_OUT:-/tmp/slam_speed}
shift 4
mkdir -p "$out"
i=0
while [ "$i" -lt "$runs" ]; do
  for build in old new; do
    eval "bin=\$$build"
    load=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/time -f "%e %U %S" -o "$out/time" "$bin" slam "$seq" --out "$out/$build" --quiet "$@" \
      >/dev/null
    read -r wall user sys <"$out/time"
    echo "$build run $i: wall $wall s, CPU $(echo "$user + $sys" | bc) s, load $load"
  done
  i=$((i + 1))
done
for f in trajectory.tum map.ply summary.json frames.csv; do
  if cmp -s "$out/old/$f" "$out/new/$f"; then echo "same bytes: $f"; else echo "DIFFERENT: $f"; fi
done
