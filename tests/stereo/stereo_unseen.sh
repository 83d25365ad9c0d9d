#!/bin/sh
# Issue 26 part 3, rerunnable: 6 pairs of a mirror unlike the shipped rigs
# (scenarios/corners/designs/unseen_stereo.yaml: a = 30 mm, b = 22 mm, focal 1400 px, 1024 x 1024,
# true baseline 100 mm; 8 x 6 board, scenes/stereo_pairs_board_8x6.yaml at the 6 rig poses of
# scenes/trajectories/stereo_pairs.yaml) rendered, calibrated by `omni3d stereo-calibrate` without
# --calib-low/--calib-high (the default path), and by cv::omnidir::stereoCalibrate on the same
# pairs (stereo_unseen); both baseline errors printed. Then the pairs with --low and --high
# swapped, and in the wrong order, must be refused (exit 3, no RIG file), and a board seen by one
# sensor only must join the joint refinement.
#
#   tests/stereo/stereo_unseen.sh OMNI3D STEREO_UNSEEN SOURCE_DIR OUT_DIR [--trajectory POSES.yaml]
#                                 [stereo_unseen flags]
#   e.g. tests/stereo/stereo_unseen.sh build/apps/omni3d build/tests/stereo/stereo_unseen . \
#        /tmp/unseen --max-pct 0.02
# --trajectory: other rig poses (default scenes/trajectories/stereo_pairs.yaml).
set -e
omni3d=$1
tool=$2
src=$3
out=$4
shift 4
trajectory="$src/scenes/trajectories/stereo_pairs.yaml"
if [ "$1" = --trajectory ]; then
  trajectory=$2
  shift 2
fi
rm -rf "$out"
mkdir -p "$out"
"$omni3d" render "$src/scenes/stereo_pairs_board_8x6.yaml" \
  --design "$src/scenarios/corners/designs/unseen_stereo.yaml" \
  --trajectory "$trajectory" --out "$out/r" --spp-axis 3 \
  --quiet --threads 1
low=$(ls "$out"/r/cam0/data/*.png)
high=$(ls "$out"/r/cam1/data/*.png)
board="--board 8x6 --square 0.04 --quiet"
# shellcheck disable=SC2086
"$omni3d" stereo-calibrate --low $low --high $high $board --out "$out/stereo_calib.yaml"
refused() {
  status=0
  # shellcheck disable=SC2086
  "$omni3d" stereo-calibrate "$@" $board --out "$out/RIG_refused.yaml" 2>"$out/refused.err" ||
    status=$?
  if [ "$status" -ne 3 ] || [ -e "$out/RIG_refused.yaml" ]; then
    echo "CHECK MISSED: stereo-calibrate $1 ... exited $status (3 expected, no RIG file):"
    cat "$out/refused.err"
    exit 4
  fi
  echo "refused (exit 3): $(tail -n 1 "$out/refused.err")"
}
# shellcheck disable=SC2086
refused --low $high --high $low
# The high images turned by one pair: every pair mismatched.
shifted="$(echo "$high" | tail -n +2) $(echo "$high" | head -n 1)"
# shellcheck disable=SC2086
refused --low $low --high $shifted
# A seventh pair whose high image has no board (the render's mask): its low board refines the
# low sensor's intrinsics in the joint refinement too.
# shellcheck disable=SC2086
"$omni3d" stereo-calibrate --low $low "$(echo "$low" | head -n 1)" --high $high \
  "$out/r/mask_high.png" $board --out "$out/RIG_single.yaml" >"$out/single.out" 2>/dev/null
if ! grep -q "1 boards seen by one sensor only" "$out/single.out"; then
  echo "CHECK MISSED: the board seen by the low sensor only is not in the joint refinement:"
  cat "$out/single.out"
  exit 4
fi
exec "$tool" "$out/r" "$out/stereo_calib.yaml" "$@"
