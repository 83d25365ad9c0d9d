#!/bin/sh
# Inputs of cli_stereo_tests: make_inputs.sh OMNI3D SOURCE_DIR OUT_DIR. Renders three pairs of
# the Table 3 board scene with a 512 x 512 rig (2 x 2 samples per pixel) into OUT_DIR/r and
# calibrates the rig from them (OUT_DIR/stereo_calib_fixture.yaml, for the epipolar tests).
set -e
omni3d=$1
src=$2
out=$3
rm -rf "$out"
mkdir -p "$out"
cp "$src/tests/apps/data/design_512.yaml" "$src/tests/apps/data/poses_3.yaml" \
   "$src/tests/apps/data/calib_512.yaml" "$out/"
cd "$out"
"$omni3d" render "$src/scenes/stereo_pairs_board.yaml" --design design_512.yaml \
  --trajectory poses_3.yaml --out r --spp-axis 2 --quiet --threads 1
"$omni3d" stereo-calibrate --low r/cam0/data/[012]*.png --high r/cam1/data/[012]*.png \
  --board 9x6 --square 0.04 --calib-low calib_512.yaml --calib-high calib_512.yaml \
  --out stereo_calib_fixture.yaml
# The same three pairs with an 8 x 6 board (cols + rows even: the corner order of each pair is
# decided by the pairs' agreement, issue 12).
"$omni3d" render "$src/scenes/stereo_pairs_board_8x6.yaml" --design design_512.yaml \
  --trajectory poses_3.yaml --out r8 --spp-axis 2 --quiet --threads 1
