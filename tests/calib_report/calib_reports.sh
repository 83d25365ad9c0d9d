#!/bin/sh
# The calibration reports for the browser test: calib_reports.sh OMNI3D CLI_STEREO_DIR OUT.
# On the cli_stereo fixture's three rendered 512 x 512 pairs (tests/apps/make_inputs.sh): the
# report of `calibrate` on the low images, of `stereo-calibrate` with the sensors' calibration
# files, and of `stereo-calibrate` calibrating each sensor itself.
set -e
omni3d=$1
in=$2
out=$3
rm -rf "$out"
mkdir -p "$out"
"$omni3d" calibrate --images "$in"/r/cam0/data --board 9x6 --square 0.04 --out "$out/calib.yaml" \
  --report "$out/calibrate"
"$omni3d" stereo-calibrate --low "$in"/r/cam0/data/*.png --high "$in"/r/cam1/data/*.png \
  --board 9x6 --square 0.04 --calib-low "$in/calib_512.yaml" --calib-high "$in/calib_512.yaml" \
  --out "$out/rig.yaml" --report "$out/stereo"
"$omni3d" stereo-calibrate --low "$in"/r/cam0/data/*.png --high "$in"/r/cam1/data/*.png \
  --board 9x6 --square 0.04 --out "$out/rig_self.yaml" --report "$out/stereo_self"
# A --report folder that holds a user's file is refused before any work (status 2): no CALIB.yaml,
# the file untouched.
mkdir -p "$out/user"
echo mine >"$out/user/notes.txt"
set +e
"$omni3d" calibrate --images "$in"/r/cam0/data --board 9x6 --square 0.04 --out "$out/never.yaml" \
  --report "$out/user" 2>"$out/refused.txt"
status=$?
set -e
[ "$status" = 2 ] || { echo "--report on a user's folder: status $status, not 2"; exit 1; }
grep -q -- "--report" "$out/refused.txt" || { echo "the refusal does not name --report"; exit 1; }
[ ! -e "$out/never.yaml" ] || { echo "CALIB.yaml written although --report was refused"; exit 1; }
[ "$(cat "$out/user/notes.txt")" = mine ] || { echo "the user's file changed"; exit 1; }
echo "calibration reports written in $out"
