#!/usr/bin/env python3
"""Writes the shipped scenes and trajectories of the paper's experiments (scenes/, scenes/trajectories/).

The files are checked in; this script documents how their poses were chosen and regenerates them
byte for byte (python3 scripts/gen_sim_scenes.py). Standard library only.

Frames (docs/ARCHITECTURE.md): rig x forward, y left, z up; the low sensor's focus is the rig
origin, the high one is `baseline` above. A board's frame has its origin at inner corner 0, x along
the corner columns, y along the rows, z its normal.
"""
import math
import os
import random

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def matvec(m, v):  # m as three columns
    return [sum(m[k][i] * v[k] for k in range(3)) for i in range(3)]


def rotation_about(axis, angle):
    x, y, z = normalize(axis)
    c, s = math.cos(angle), math.sin(angle)
    # columns of the rotation matrix
    return [[c + x * x * (1 - c), y * x * (1 - c) + z * s, z * x * (1 - c) - y * s],
            [x * y * (1 - c) - z * s, c + y * y * (1 - c), z * y * (1 - c) + x * s],
            [x * z * (1 - c) + y * s, y * z * (1 - c) - x * s, c + z * z * (1 - c)]]


def matmul(a, b):  # column matrices
    return [matvec(a, col) for col in b]


def transpose(m):
    return [[m[j][i] for j in range(3)] for i in range(3)]


def quaternion(m):  # (w, x, y, z) of a column rotation matrix
    r = lambda i, j: m[j][i]
    tr = r(0, 0) + r(1, 1) + r(2, 2)
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        q = [0.25 * s, (r(2, 1) - r(1, 2)) / s, (r(0, 2) - r(2, 0)) / s, (r(1, 0) - r(0, 1)) / s]
    elif r(0, 0) > r(1, 1) and r(0, 0) > r(2, 2):
        s = math.sqrt(1.0 + r(0, 0) - r(1, 1) - r(2, 2)) * 2
        q = [(r(2, 1) - r(1, 2)) / s, 0.25 * s, (r(0, 1) + r(1, 0)) / s, (r(0, 2) + r(2, 0)) / s]
    elif r(1, 1) > r(2, 2):
        s = math.sqrt(1.0 + r(1, 1) - r(0, 0) - r(2, 2)) * 2
        q = [(r(0, 2) - r(2, 0)) / s, (r(0, 1) + r(1, 0)) / s, 0.25 * s, (r(1, 2) + r(2, 1)) / s]
    else:
        s = math.sqrt(1.0 + r(2, 2) - r(0, 0) - r(1, 1)) * 2
        q = [(r(1, 0) - r(0, 1)) / s, (r(0, 2) + r(2, 0)) / s, (r(1, 2) + r(2, 1)) / s, 0.25 * s]
    if q[0] < 0:
        q = [-c for c in q]
    return normalize(q)


def fmt(v):
    return "[" + ", ".join("%.6f" % c for c in v) + "]"


def pose_yaml(rotation, translation):
    w, x, y, z = quaternion(rotation)
    return ("{translation: %s, rotation: {w: %.9f, x: %.9f, y: %.9f, z: %.9f}}"
            % (fmt(translation), w, x, y, z))


def facing_frame(normal_into_board):
    """Board axes: z along normal_into_board, x horizontal (up x z), y = z x x (down-ish)."""
    z = normalize(normal_into_board)
    x = normalize(cross([0, 0, 1], z))
    y = cross(z, x)
    return [x, y, z]


def board_origin(centre, axes, cols, rows, square):
    x, y, _ = axes
    return [centre[i] - 0.5 * (cols - 1) * square * x[i] - 0.5 * (rows - 1) * square * y[i]
            for i in range(3)]


def write(path, text):
    full = os.path.join(ROOT, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, "w") as f:
        f.write(text)


BOARD = dict(cols=9, rows=6, square=0.04, margin=0.04)


def board_yaml(name, axes, origin, cols, rows, square, margin, indent="  "):
    return (f"{indent}- name: {name}\n{indent}  type: board\n"
            f"{indent}  pose: {pose_yaml(axes, origin)}\n"
            f"{indent}  inner_cols: {cols}\n{indent}  inner_rows: {rows}\n"
            f"{indent}  square: {square}\n{indent}  margin: {margin}\n")


def calibration_scene():
    # The board lies at the world origin (identity pose); the rig moves around it.
    write("scenes/calib_board.yaml",
          "# Calibration: one 9 x 6 inner-corner checkerboard (40 mm squares, 40 mm white margin) at\n"
          "# the world origin, alone in front of a grey background. The rig poses that view it are\n"
          "# the trajectories calib_set_a.yaml and calib_set_b.yaml (scripts/gen_sim_scenes.py).\n"
          "background: 0.35\nlighting: {ambient: 1.0}\nobjects:\n"
          "  - name: board\n    type: board\n    inner_cols: 9\n    inner_rows: 6\n"
          "    square: 0.04\n    margin: 0.04\n")


def calibration_views(name, seed, count, both_every, note):
    """Rig poses (world_from_rig) that see the board at the world origin.

    Each view draws the board's centre in the rig frame (distance, azimuth, elevation relative to
    the mid-point of the rig's two foci) and tilts it about its own axes; every `both_every`-th view
    keeps the board near the mid-height so that it is fully visible in both sensors of the 10 cm rig
    (relative pose, Table 3). Others go nearer the rim and further down.
    """
    rng = random.Random(seed)
    cols, rows, square = BOARD["cols"], BOARD["rows"], BOARD["square"]
    centre_in_board = [0.5 * (cols - 1) * square, 0.5 * (rows - 1) * square, 0.0]
    lines = []
    for k in range(count):
        both = k % both_every == 0
        distance = rng.uniform(0.55, 0.9) if both else rng.uniform(0.42, 1.0)
        azimuth = 2 * math.pi * (k + rng.uniform(-0.3, 0.3)) / count
        elevation = math.radians(rng.uniform(-14, -4) if both else rng.uniform(-38, 6))
        mid_height = 0.05  # half the 10 cm baseline
        c = [distance * math.cos(elevation) * math.cos(azimuth),
             distance * math.cos(elevation) * math.sin(azimuth),
             mid_height + distance * math.sin(elevation)]
        axes = facing_frame([c[0], c[1], c[2] - mid_height])  # z points away from the rig
        tilt_x = math.radians(rng.uniform(-35, 35))
        tilt_y = math.radians(rng.uniform(-35, 35))
        spin = math.radians(rng.uniform(-20, 20))
        axes = matmul(axes, matmul(rotation_about([1, 0, 0], tilt_x),
                                   matmul(rotation_about([0, 1, 0], tilt_y),
                                          rotation_about([0, 0, 1], spin))))
        # rig_from_board: rotation `axes`, translation puts the board centre at c.
        rc = matvec(axes, centre_in_board)
        t_rig_from_board = [c[i] - rc[i] for i in range(3)]
        # world_from_rig = (rig_from_board)^-1 since world = board frame.
        r_inv = transpose(axes)
        t_inv = [-v for v in matvec(r_inv, t_rig_from_board)]
        lines.append("  - " + pose_yaml(r_inv, t_inv) +
                     ("   # both sensors" if both else ""))
    write(f"scenes/trajectories/{name}.yaml",
          f"# {note}\n# Rig poses around the fixed board of scenes/calib_board.yaml "
          f"(scripts/gen_sim_scenes.py, seed {seed}).\nkind: poses\nframe_rate: 1\nposes:\n" +
          "\n".join(lines) + "\n")


def wall_board(name, wall_point, into_wall, cols, rows, square, margin, height):
    axes = facing_frame(into_wall)
    centre = [wall_point[0] - 0.005 * into_wall[0], wall_point[1] - 0.005 * into_wall[1], height]
    return board_yaml(name, axes, board_origin(centre, axes, cols, rows, square), cols, rows,
                      square, margin)


ROOM_HEADER = """lighting:
  ambient: 0.75
  directional:
    - {direction: [0.3, 0.2, -1.0], intensity: 0.3, shadows: true}
background: 0.0
objects:
  - name: room
    type: box
    pose: {translation: %s}
    size: %s
    material: {texture: {type: noise, feature_size: 0.4, octaves: 5, mean: 0.72, contrast: 0.25, seed: 11}}
  - name: floor
    type: quad
    pose: {translation: %s}
    size: %s
    material: {texture: {type: bricks, brick_width: 0.3, brick_height: 0.3, mortar: 0.01, brick_value: 0.5, mortar_value: 0.3, variation: 0.1, seed: 5}}
"""


def room_scene():
    # Room x in [-1.5, 3.5], y in [-1.5, 2.5], z in [0, 2.6]; the rig stands at the origin with
    # its low focus 0.8 m above the floor (trajectories/room_static.yaml).
    text = ("# Table 5: five grids on three walls of a room (front x = 3.5, left y = 2.5, right\n"
            "# y = -1.5), 1.5 to 3.6 m from the rig at (0, 0, 0.8). 8 x 6 inner corners, 100 mm squares.\n")
    text += ROOM_HEADER % (fmt([1.0, 0.5, 1.3]), fmt([5.0, 4.0, 2.6]), fmt([1.0, 0.5, 0.002]),
                           fmt([5.0, 4.0]))
    g = dict(cols=8, rows=6, square=0.1, margin=0.06)
    text += wall_board("grid1", [0.3, -1.5], [0, -1, 0], height=0.85, **g)
    text += wall_board("grid2", [3.5, -0.7], [1, 0, 0], height=0.95, **g)
    text += wall_board("grid3", [3.5, 1.1], [1, 0, 0], height=0.95, **g)
    text += wall_board("grid4", [0.9, 2.5], [0, 1, 0], height=0.85, **g)
    text += wall_board("grid5", [2.6, 2.5], [0, 1, 0], height=0.9, **g)
    write("scenes/room_five_grids.yaml", text)
    write("scenes/trajectories/room_static.yaml",
          "# One frame: the rig at the room's origin, low focus 0.8 m above the floor.\n"
          "kind: poses\nposes:\n  - {translation: [0, 0, 0.8], rpy_deg: [0, 0, 0]}\n")


def rail_scene():
    text = ("# Table 4: the graduated rail. Five patterns around a room; the rig moves along x\n"
            "# from 0 to 600 mm in 100 mm steps (trajectories/rail_steps.yaml).\n")
    text += ROOM_HEADER % (fmt([0.8, 0.0, 1.3]), fmt([4.4, 3.6, 2.6]), fmt([0.8, 0.0, 0.002]),
                           fmt([4.4, 3.6]))
    g = dict(cols=8, rows=6, square=0.08, margin=0.05)
    text += wall_board("pattern1", [3.0, -0.4], [1, 0, 0], height=0.8, **g)
    text += wall_board("pattern2", [1.0, 1.8], [0, 1, 0], height=0.75, **g)
    text += wall_board("pattern3", [-0.2, 1.8], [0, 1, 0], height=0.8, **g)
    text += wall_board("pattern4", [0.6, -1.8], [0, -1, 0], height=0.75, **g)
    text += wall_board("pattern5", [-1.4, 0.3], [-1, 0, 0], height=0.8, **g)
    write("scenes/rail_five_patterns.yaml", text)
    poses = "".join("  - {translation: [%.1f, 0, 0.8], rpy_deg: [0, 0, 0]}\n" % (0.1 * k)
                    for k in range(7))
    write("scenes/trajectories/rail_steps.yaml",
          "# The rail: 0, 100, ..., 600 mm along the rig's x axis, one frame per step.\n"
          "kind: poses\nframe_rate: 1\nposes:\n" + poses)


def facade_scene():
    rng = random.Random(7)
    text = ("# Section 5.4: a 30 m building front with man-made (bricks, windows, posters, doors) and\n"
            "# natural (hedges, trees, lawn) texture. The robot drives along it\n"
            "# (trajectories/facade_drive.yaml), the facade 4 m to its left.\n")
    text += """lighting:
  ambient: 0.7
  directional:
    - {direction: [0.4, -0.5, -0.75], intensity: 0.45, shadows: true}
background: 0.85
objects:
  - name: ground
    type: quad
    pose: {translation: [15, 0, 0]}
    size: [60, 40]
    material: {texture: {type: noise, feature_size: 0.5, octaves: 6, mean: 0.4, contrast: 0.5, seed: 21}}
  - name: facade
    type: quad
    pose: {translation: [15, 4.0, 4.0], rpy_deg: [90, 0, 0]}
    size: [32, 8]
    material: {texture: {type: bricks, brick_width: 0.24, brick_height: 0.075, mortar: 0.012, brick_value: 0.5, mortar_value: 0.82, variation: 0.18, seed: 3}}
"""
    for k in range(12):
        x = 1.0 + 2.5 * k
        for level, z in enumerate([1.6, 4.6]):
            text += ("  - name: window_%d_%d\n    type: quad\n"
                     "    pose: {translation: [%.2f, 3.98, %.2f], rpy_deg: [90, 0, 0]}\n"
                     "    size: [1.2, 1.5]\n"
                     "    material: {texture: {type: poster, shape_count: 12, min_size: 0.1, "
                     "max_size: 0.5, background: 0.15, seed: %d}}\n" % (k, level, x, z, 100 + 2 * k + level))
    for k in range(4):
        text += ("  - name: poster_%d\n    type: quad\n"
                 "    pose: {translation: [%.2f, 3.97, 1.3], rpy_deg: [90, 0, 0]}\n"
                 "    size: [0.9, 1.2]\n"
                 "    material: {texture: {type: poster, shape_count: 30, min_size: 0.05, "
                 "max_size: 0.35, background: 0.9, seed: %d}}\n" % (k, 2.2 + 7.5 * k, 200 + k))
    for k in range(6):
        x = 2.0 + 5.0 * k + rng.uniform(-0.8, 0.8)
        text += ("  - name: hedge_%d\n    type: box\n    pose: {translation: [%.2f, -3.5, 0.5]}\n"
                 "    size: [%.2f, 0.8, 1.0]\n"
                 "    material: {texture: {type: noise, feature_size: 0.08, octaves: 5, mean: 0.35, "
                 "contrast: 0.6, seed: %d}}\n" % (k, x, rng.uniform(2.0, 3.5), 300 + k))
    for k in range(5):
        x = 4.5 + 6.0 * k + rng.uniform(-1, 1)
        text += ("  - name: trunk_%d\n    type: box\n    pose: {translation: [%.2f, -5.5, 1.5]}\n"
                 "    size: [0.3, 0.3, 3.0]\n"
                 "    material: {texture: {type: noise, feature_size: 0.05, octaves: 4, mean: 0.3, "
                 "contrast: 0.5, seed: %d}}\n" % (k, x, 400 + k))
        text += ("  - name: crown_%d\n    type: box\n    pose: {translation: [%.2f, -5.5, 3.8], "
                 "rpy_deg: [0, 0, %.1f]}\n    size: [2.2, 2.2, 1.8]\n"
                 "    material: {texture: {type: noise, feature_size: 0.12, octaves: 6, mean: 0.4, "
                 "contrast: 0.7, seed: %d}}\n" % (k, x, rng.uniform(0, 90), 500 + k))
    write("scenes/building_front.yaml", text)
    write("scenes/trajectories/facade_drive.yaml",
          "# 30 m along the building front at 0.5 m/s, a frame every 0.5 m; a gentle S curve.\n"
          "kind: spline\nframe_rate: 1\nspeed: 0.5\nheight: 0.8\n"
          "waypoints: [[0, 0], [7.5, 0.4], [15, -0.3], [22.5, 0.3], [30, 0]]\n"
          "odometry: {distance_sigma_per_m: 0.02, heading_sigma_per_m: 0.01, heading_sigma_per_rad: 0.03}\n")


if __name__ == "__main__":
    calibration_scene()
    calibration_views("calib_set_a", 1, 24, 3, "Calibration set A (Table 1/2: calibrate).")
    calibration_views("calib_set_b", 2, 20, 3, "Calibration set B (Table 2: a second, different set to test on).")
    room_scene()
    rail_scene()
    facade_scene()
