#!/usr/bin/env bash
# The capture figure of issue 11, on the emulated V4L2 devices (tests/capture/v4l2_emu.cpp,
# LD_PRELOAD): two 1280x1024 streams at 30 fps for DURATION seconds (default 60) through the real
# capture code (ioctls, mmap buffers, decoding, pairing, atomic PNG writing). Prints, from the
# run's capture.json: pairs written, frames lost (driver sequence gaps + pairs the writer could not
# take + unmatched frames), skew, and the CPU cost per pair (whole process; capture thread alone).
# The emulator's own per-frame cost is one memcpy of the frame into the mapped buffer (frames are
# encoded once, before streaming). Not part of ctest.
#
#   tests/bench/capture_bench.sh [OUT_DIR]     # env: OMNI3D_BUILD (default build/), DURATION,
#                                              #      FORMATS (default "YUYV MJPG GREY"), OFFSET_US
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
build=${OMNI3D_BUILD:-$repo/build}
out=${1:-${TMPDIR:-/tmp}/omni3d_capture_bench}
duration=${DURATION:-60}
omni3d="$build/apps/omni3d"
emu="$build/tests/capture/libv4l2_emu.so"
for f in "$omni3d" "$emu"; do
  [[ -e "$f" ]] || { echo "capture_bench: build omni3d and v4l2_emu first ($f missing)" >&2; exit 2; }
done
mkdir -p "$out"
for format in ${FORMATS:-YUYV MJPG GREY}; do
  seq="$out/seq_$format"
  rm -rf "$seq"
  env LD_PRELOAD="$emu" OMNI3D_EMU1_OFFSET_US="${OFFSET_US:-1500}" "$omni3d" capture \
    --low /dev/video-emu0 --high /dev/video-emu1 --size 1280x1024 --fps 30 --format "$format" \
    --duration "$duration" --quiet --out "$seq" >/dev/null
  python3 - "$seq/capture.json" "$format" <<'EOF'
import json, sys
c = json.load(open(sys.argv[1]))
pairs = c["pairs_written"]
lost_driver = sum(cam["frames_lost"] for cam in c["cameras"])
lost = lost_driver + c["pairs_lost_to_writer"] + c["pairs_dropped_skew"]
received = [cam["frames_received"] for cam in c["cameras"]]
print(f"{sys.argv[2]}: {pairs} pairs in {c['wall_s']:.1f} s ({pairs / c['wall_s']:.2f} pairs/s), "
      f"frames received {received[0]} + {received[1]}, lost {lost} (driver {lost_driver}, "
      f"writer {c['pairs_lost_to_writer']}, skew {c['pairs_dropped_skew']}; unmatched "
      f"{c['unmatched_low']} + {c['unmatched_high']}), skew mean {c['skew_ms']['mean_abs']:.3f} "
      f"max {c['skew_ms']['max_abs']:.3f} ms, CPU per pair {1000 * c['cpu_s'] / max(pairs, 1):.2f} ms "
      f"(capture thread {1000 * c['capture_thread_cpu_s'] / max(pairs, 1):.2f} ms)")
EOF
done
