#!/bin/sh
# Inputs of cli_slam_map_tests: make_slam_map_inputs.sh OMNI3D SOURCE_DIR OUT_DIR. Renders two
# drives through scenes/building_front.yaml at 512 x 512 (one sample per pixel): a (5 frames) and b
# (4 frames, on another line); maps a (OUT_DIR/slam_a, OUT_DIR/map_a).
set -e
omni3d=$1 src=$2 out=$3
rm -rf "$out" && mkdir -p "$out" && cp "$src/tests/apps/data/stereo_calib_design_512.yaml" "$out/"
cd "$out"
for d in a b; do
  "$omni3d" render "$src/scenes/building_front.yaml" --design "$src/designs/paper_stereo_10cm_512.yaml" \
    --trajectory "$src/tests/apps/data/slam_drive_$d.yaml" --out "drive_$d" --spp-axis 1 --quiet
done
"$omni3d" slam drive_a --stereo-calib stereo_calib_design_512.yaml --max-features 1500 --out slam_a \
  --save-map map_a --quiet
