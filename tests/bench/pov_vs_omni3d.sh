#!/usr/bin/env bash
# Side-by-side speed of the two renderers (issue 4): the same scene, sensor and frame at
# 1024 x 1024 with matched anti-aliasing (4 x 4 stratified rays per pixel, box filter, in both:
# POV-Ray renders 4096 x 4096 without its own anti-aliasing and is box-filtered), rendered by
# POV-Ray and by omni3d one after the other in one run, with the same number of threads.
# Prints both times and their ratio (goal: omni3d >= 20x faster). Not part of ctest.
#
#   tests/bench/pov_vs_omni3d.sh [OUT_DIR]        # env: OMNI3D_BUILD (default build/), THREADS,
#                                                 #      REPEAT (default 1)
#
# With REPEAT=N the comparison runs N times (each run: POV-Ray, then omni3d) and the summary gives,
# for each renderer, the median and the best of its N times, and the ratios of medians and of
# bests: on a shared machine one run's ratio varies by tens of percent.
#
# Times: omni3d = Renderer construction (Embree scene) + render of the sensor; POV-Ray = the
# whole process (parse incl. reading the texture image maps, trace, writing the EXR), and its
# own trace time alone. The renders are also compared (PSNR, corners) as a by-product.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
build=${OMNI3D_BUILD:-$repo/build}
out=${1:-${TMPDIR:-/tmp}/omni3d_pov_vs_omni3d}
threads=${THREADS:-$(nproc)}
omni3d="$build/apps/omni3d"
[[ -x "$omni3d" ]] || { echo "pov_vs_omni3d: build omni3d first ($omni3d missing)" >&2; exit 2; }

repeat=${REPEAT:-1}
times=$(mktemp)
trap 'rm -f "$times"' EXIT
for ((run = 1; run <= repeat; ++run)); do
  "$omni3d" compare-renderers "$repo/tests/sim/data/pov_agreement_scene.yaml" \
    --design "$repo/designs/paper_stereo_10cm.yaml" --sensor low --frame 0 --samples 4 \
    --threads "$threads" --povray-threads "$threads" --texels-per-metre 500 --out "$out"
  jq -r '."0".low | "\(.omni3d_seconds) \(.povray_seconds)"' "$out/agreement.json" >>"$times"
done

jq -r --arg t "$threads" '."0".low |
  "resolution       \(.width)x\(.height), \(.samples_per_axis)x\(.samples_per_axis) rays per pixel, \($t) thread(s) each",
  "omni3d           \(.omni3d_seconds) s",
  "POV-Ray          \(.povray_seconds) s (parse \(.povray_parse_seconds) s, trace \(.povray_trace_seconds) s)",
  "ratio            \(.povray_seconds / .omni3d_seconds)x (POV-Ray process / omni3d)",
  "ratio, trace     \(.povray_trace_seconds / .omni3d_seconds)x (POV-Ray trace only / omni3d)",
  "agreement        PSNR \(.psnr_db) dB in the disc, corners \(.corner_rms_px) px rms over \(.corners)"' \
  "$out/agreement.json"

if ((repeat > 1)); then
  jq -rs 'def median: sort | if length % 2 == 1 then .[length / 2 | floor]
                              else (.[length / 2 - 1] + .[length / 2]) / 2 end;
    [.[] | .[0]] as $o | [.[] | .[1]] as $p |
    "over \($o | length) runs    omni3d median \($o | median) s, best \($o | min) s; POV-Ray median \($p | median) s, best \($p | min) s",
    "ratio of medians \(($p | median) / ($o | median))x, ratio of bests \(($p | min) / ($o | min))x",
    "ratio per run    \([range(0; $o | length) | $p[.] / $o[.] * 10 | round / 10])"' \
    <(awk '{print "[" $1 "," $2 "]"}' "$times")
fi
