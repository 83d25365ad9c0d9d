#!/usr/bin/python3
"""Runs docs/walkthrough.md's commands, as written there, on emulated cameras fed with renders.

    run_walkthrough.py --omni3d BIN --emu LIBV4L2_EMU.so --fixture CLI_STEREO_DIR --work DIR DOC

The walkthrough marks what it runs with HTML comments (invisible when the Markdown is shown):

    <!-- walkthrough: run [cameras=board|drive] -->   the next ```sh block is run by bash, in DIR,
                                                      with the emulated cameras (v4l2_emu.cpp)
                                                      serving that render's frames
    <!-- walkthrough: output -->                      the next ``` block is what the last run
                                                      block prints on stdout: each of its lines
                                                      must come, in order, numbers being free
    Writes: `a`, `b/c`                                a line of the step: these files must exist
                                                      after it (names with <...> are patterns)

The variables that the walkthrough asks the user to set (LOW, HIGH, STREAM, BOARD_PAIRS,
DRIVE_PAIRS) are set here to the emulated cameras and tiny captures. The board is the cli_stereo
fixture's render (three pairs of the Table 3 board, 512 x 512); the drive is rendered here along
the building front. omni3d is found on PATH, as the user's would be. Then the walkthrough's score
(the distance from the first to the last pose of the SLAM trajectory) is compared with the
render's truth over the captured pairs, and the rig's baseline and rotation with the true ones.
Exit status: 0 the walkthrough ran and its results hold, 1 otherwise (the reason printed).
"""
import argparse
import glob
import math
import os
import re
import shutil
import subprocess
import sys

import matplotlib.image

# What the user sets in the walkthrough, for the emulated cameras (their size is the renders').
USER_VARIABLES = {"LOW": "/dev/video-emu0", "HIGH": "/dev/video-emu1",
                  "STREAM": "--size 512x512 --fps 15 --format GREY",
                  "BOARD_PAIRS": "3", "DRIVE_PAIRS": "5"}
DRIVE_FRAMES = 10  # rendered: the capture may start a few frames late on a loaded machine (the
# emulated cameras run on the wall clock) and must not wrap round to frame 0 before its last pair
TRUE_BASELINE_M = 0.10  # tests/apps/data/design_512.yaml
MAX_DISTANCE_ERROR = 0.10  # the score against truth (the paper's SLAM: about 12 %)
MAX_BASELINE_ERROR = 0.01
# The rig's rotation (truth: none), where a rig takes up its sensors' intrinsic errors: with the
# two 3-view calibrations held (their skew and tangential terms) it was 2.6 mrad and the drive
# 7.8-12.1 % short; refined jointly (the walkthrough's step 4) 0.3 mrad and 0.16 % long.
MAX_ROTATION_ERROR_RAD = 1e-3


class Failure(Exception):
    pass


def parse_steps(doc):
    """The marked blocks in order: [{"run", "cameras", "line", "output", "writes"}]."""
    lines = open(doc).read().split("\n")
    steps, i, marker = [], 0, None
    while i < len(lines):
        m = re.match(r"<!-- walkthrough: (run|output)(?: cameras=(\w+))? -->\s*$", lines[i])
        if m:
            marker = m
        elif lines[i].startswith("```") and marker:
            end = lines.index("```", i + 1)
            block = lines[i + 1:end]
            if marker.group(1) == "run":
                steps.append({"run": "\n".join(block), "cameras": marker.group(2),
                              "line": i + 2, "output": [], "writes": []})
            elif steps:
                steps[-1]["output"] = [b for b in block if b.strip()]
            marker, i = None, end
        elif lines[i].startswith("Writes:") and steps:
            steps[-1]["writes"] += re.findall(r"`([^`]+)`", lines[i])
        i += 1
    return steps


def line_pattern(line):
    """A documented output line as a regular expression: every number may differ."""
    parts = re.split(r"(-?\d+(?:\.\d+)?(?:e[-+]?\d+)?)", line)
    return "".join(r"-?[0-9.e+-]+" if k % 2 else re.escape(p) for k, p in enumerate(parts))


def check_output(step, stdout):
    printed = stdout.split("\n")
    at = 0
    for expected in step["output"]:
        pattern = re.compile(line_pattern(expected) + "$")
        while at < len(printed) and not pattern.match(printed[at]):
            at += 1
        if at == len(printed):
            raise Failure("line %d: the documented output line %r is not printed (in order); "
                          "printed:\n%s" % (step["line"], expected, stdout))
        at += 1


def camera_env(args, renders, cameras):
    if not cameras:
        return {}
    low, high = renders[cameras]
    return {"LD_PRELOAD": args.emu, "OMNI3D_EMU_FROM_START": "1",
            "OMNI3D_EMU0_FRAMES": low, "OMNI3D_EMU1_FRAMES": high}


def run_step(args, renders, step):
    env = dict(os.environ, **USER_VARIABLES, **camera_env(args, renders, step["cameras"]))
    env["PATH"] = os.path.dirname(os.path.abspath(args.omni3d)) + os.pathsep + env["PATH"]
    print("$ " + step["run"].replace("\n", "\n$ "), flush=True)
    r = subprocess.run(["bash", "-euo", "pipefail", "-c", step["run"]], cwd=args.work, env=env,
                       capture_output=True, text=True, timeout=300)
    sys.stdout.write(r.stdout)
    if r.returncode != 0:
        raise Failure("line %d exited with %d:\n%s" % (step["line"], r.returncode, r.stderr))
    check_output(step, r.stdout)
    for name in step["writes"]:
        if not glob.glob(os.path.join(args.work, re.sub(r"<[^>]*>", "*", name))):
            raise Failure("line %d: the documented file %s was not written" % (step["line"], name))
    return r.stdout


def render_drive(args):
    """DRIVE_FRAMES 8-bit frames 0.5 m apart along the building front, with the fixture's rig."""
    with open(os.path.join(args.work, "drive_truth.yaml"), "w") as f:
        f.write("kind: spline\nframe_rate: 1\nspeed: 0.5\nheight: 0.8\n"
                "waypoints: [[0, 0], [%g, 0.1]]\n" % (0.5 * (DRIVE_FRAMES - 1)))
    subprocess.run([args.omni3d, "render", os.path.join(args.source, "scenes/building_front.yaml"),
                    "--design", os.path.join(args.fixture, "design_512.yaml"), "--trajectory",
                    "drive_truth.yaml", "--bits", "8", "--spp-axis", "1", "--quiet", "--out",
                    "render_drive"], cwd=args.work, check=True)
    return os.path.join(args.work, "render_drive")


def frames_of(sequence, camera):
    """The images of a sequence's camera in time order."""
    rows = open(os.path.join(sequence, camera, "data.csv")).read().split("\n")[1:]
    return [os.path.join(sequence, camera, "data", r.split(",")[1]) for r in rows if r]


def truth_positions(render):
    """The rig's position per rendered frame (trajectory_truth.tum)."""
    out = []
    for line in open(os.path.join(render, "trajectory_truth.tum")):
        if line.strip() and not line.startswith("#"):
            out.append([float(v) for v in line.split()[1:4]])
    return out


def rendered_index(image, rendered):
    pixels = matplotlib.image.imread(image)
    for k, other in enumerate(rendered):
        if pixels.shape == other.shape and (pixels == other).all():
            return k
    raise Failure("captured image %s is no rendered frame" % image)


def check_score(render, work, score_stdout):
    """The walkthrough's score against the render's truth over the captured pairs."""
    m = re.search(r"start to end: ([0-9.]+) m over (\d+) poses", score_stdout)
    if not m:
        raise Failure("no score printed: " + score_stdout)
    rendered = [matplotlib.image.imread(f) for f in frames_of(render, "cam0")]
    captured = [rendered_index(f, rendered) for f in frames_of(os.path.join(work, "drive"), "cam0")]
    # In time order; a frame the capture dropped under load leaves a gap, which SLAM must bridge.
    if any(b <= a for a, b in zip(captured, captured[1:])):
        raise Failure("the capture is not the render's frames in time order: %s" % captured)
    truth = truth_positions(render)
    true_m = math.dist(truth[captured[0]], truth[captured[-1]])
    estimated_m = float(m.group(1))
    error = abs(estimated_m - true_m) / true_m
    print("score: start to end %.4f m, truth %.4f m over rendered frames %d-%d: error %.2f %%"
          % (estimated_m, true_m, captured[0], captured[-1], 100 * error))
    if int(m.group(2)) != len(captured):
        raise Failure("%s poses for %d captured pairs" % (m.group(2), len(captured)))
    if error > MAX_DISTANCE_ERROR:
        raise Failure("distance error %.2f %% above %.0f %%" % (100 * error,
                                                                 100 * MAX_DISTANCE_ERROR))


def check_rig(work):
    text = open(os.path.join(work, "stereo_calib.yaml")).read()
    m = re.search(r"^baseline_m: ([-0-9.e+]+)", text, re.M)
    if not m:
        raise Failure("stereo_calib.yaml has no baseline_m")
    error = abs(float(m.group(1)) - TRUE_BASELINE_M) / TRUE_BASELINE_M
    print("rig: baseline %s m, truth %g m: error %.3f %%" % (m.group(1), TRUE_BASELINE_M,
                                                           100 * error))
    if error > MAX_BASELINE_ERROR:
        raise Failure("baseline error %.3f %% above %.0f %%" % (100 * error,
                                                               100 * MAX_BASELINE_ERROR))
    m = re.search(r"^high_from_low:\n  rotation: \{w: ([-0-9.e+]+), x: ([-0-9.e+]+), "
                  r"y: ([-0-9.e+]+), z: ([-0-9.e+]+)\}", text, re.M)
    if not m:
        raise Failure("stereo_calib.yaml has no high_from_low rotation")
    w, x, y, z = (float(v) for v in m.groups())
    angle = 2 * math.atan2(math.sqrt(x * x + y * y + z * z), abs(w))
    print("rig: rotation %.3f mrad, truth 0" % (1000 * angle))
    if angle > MAX_ROTATION_ERROR_RAD:
        raise Failure("rig rotation %.3f mrad above %g mrad" % (1000 * angle,
                                                               1000 * MAX_ROTATION_ERROR_RAD))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("doc")
    for flag in ("--omni3d", "--emu", "--fixture", "--work", "--source"):
        parser.add_argument(flag, required=True)
    args = parser.parse_args()
    for name in ("omni3d", "emu", "fixture", "work", "source"):
        setattr(args, name, os.path.abspath(getattr(args, name)))
    steps = parse_steps(args.doc)
    if not any("omni3d slam" in s["run"] for s in steps):
        print("FAIL: %s marks no `omni3d slam` step" % args.doc)
        return 1
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    board = os.path.join(args.fixture, "r")
    drive = render_drive(args)
    renders = {name: (os.path.join(r, "cam0", "data"), os.path.join(r, "cam1", "data"))
               for name, r in (("board", board), ("drive", drive))}
    try:
        outputs = [run_step(args, renders, step) for step in steps]
        check_rig(args.work)
        check_score(drive, args.work, outputs[-1])
    except Failure as e:
        print("FAIL: %s: %s" % (args.doc, e))
        return 1
    print("ok: %d steps of %s" % (len(steps), args.doc))
    return 0


if __name__ == "__main__":
    sys.exit(main())
