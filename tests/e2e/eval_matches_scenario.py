#!/usr/bin/python3
"""`omni3d eval` on the SLAM outputs of a scenario, against the scenario's own scores and against
an independent computation (numpy: Umeyama, APE, RPE) from the same files.

    eval_matches_scenario.py OMNI3D SCENARIO_OUT EVAL_OUT

SCENARIO_OUT is a slam scenario's folder (metrics.json, slam/trajectory.tum,
slam/trajectory_truth_low.tum). Runs `omni3d eval` twice (--delta 1 frames with --plot into
EVAL_OUT, and --delta 1 --delta-unit m) and fails (exit 1, every difference printed) unless:
APE rmse, max and rotation rmse and the drift equal metrics.json's slam.slam values; the RPE over
1 m equals its rpe_1m (a mean of |t_E| per metre); and APE and RPE equal numpy's.
"""
import json
import os
import subprocess
import sys

import numpy as np


def read_tum(path):
    rows = [line.split() for line in open(path, encoding="utf-8")
            if line.strip() and not line.startswith("#")]
    a = np.array(rows, dtype=float)
    return a[:, 0], a[:, 1:4], a[:, 4:8]  # t, p, q (x y z w)


def matrix(q):
    x, y, z, w = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def umeyama(est, ref):
    """Rotation and translation (no scale) with ref ~ R est + t: Umeyama (1991), eqs 38-41."""
    mu_e, mu_r = est.mean(0), ref.mean(0)
    cov = (ref - mu_r).T @ (est - mu_e) / len(est)
    u, _, vt = np.linalg.svd(cov)
    s = np.eye(3)
    if np.linalg.det(u) * np.linalg.det(vt) < 0:
        s[2, 2] = -1
    r = u @ s @ vt
    return r, mu_r - r @ mu_e


def angle_deg(r):
    return np.degrees(np.arccos(np.clip((np.trace(r) - 1) / 2, -1, 1)))


def independent(truth_file, est_file):
    t_ref, p_ref, q_ref = read_tum(truth_file)
    t_est, p_est, q_est = read_tum(est_file)
    keep = [i for i, t in enumerate(t_est) if np.min(np.abs(t_ref - t)) <= 0.01]
    ref_i = [int(np.argmin(np.abs(t_ref - t_est[i]))) for i in keep]
    p_e, p_r = p_est[keep], p_ref[ref_i]
    r_e = [matrix(q) for q in q_est[keep]]
    r_r = [matrix(q) for q in q_ref[ref_i]]
    rot, trans = umeyama(p_e, p_r)
    ape = np.linalg.norm((rot @ p_e.T).T + trans - p_r, axis=1)
    ape_rot = [angle_deg(a.T @ (rot @ b)) for a, b in zip(r_r, r_e)]
    rpe = []
    for i in range(len(keep) - 1):  # delta 1 frame: E = (ref_i^-1 ref_j)^-1 (est_i^-1 est_j)
        j = i + 1
        d_ref = r_r[i].T @ (p_r[j] - p_r[i])
        d_est = r_e[i].T @ (p_e[j] - p_e[i])
        rel_ref = r_r[i].T @ r_r[j]
        rpe.append(np.linalg.norm(rel_ref.T @ (d_est - d_ref)))
    return {"ape_rmse": float(np.sqrt(np.mean(ape ** 2))), "ape_max": float(ape.max()),
            "ape_std": float(np.std(ape)), "ape_median": float(np.median(ape)),
            "ape_rotation_rmse": float(np.sqrt(np.mean(np.square(ape_rot)))),
            "rpe_rmse": float(np.sqrt(np.mean(np.square(rpe)))), "rpe_max": float(np.max(rpe))}


def run_eval(omni3d, truth, est, out, *flags):
    subprocess.run([omni3d, "eval", truth, est, "--out", out, *flags], check=True)
    with open(os.path.join(out, "metrics.json"), encoding="utf-8") as f:
        return json.load(f)["stages"]["eval"]["metrics"]


def main(argv):
    omni3d, scenario_out, eval_out = argv[1:4]
    slam_dir = os.path.join(scenario_out, "slam")
    truth = os.path.join(slam_dir, "trajectory_truth_low.tum")
    est = os.path.join(slam_dir, "trajectory.tum")
    with open(os.path.join(scenario_out, "metrics.json"), encoding="utf-8") as f:
        scored = json.load(f)["stages"]["slam"]["metrics"]["slam"]
    frames = run_eval(omni3d, truth, est, eval_out, "--plot")
    metres = run_eval(omni3d, truth, est, eval_out + "_1m", "--delta", "1", "--delta-unit", "m")
    mine = independent(truth, est)
    ape, rpe = frames["ape"], frames["rpe"]
    comparisons = [
        ("APE rmse = metrics.json ate_rmse_m", ape["translation_m"]["rmse"], scored["ate_rmse_m"]),
        ("APE max = ate_max_m", ape["translation_m"]["max"], scored["ate_max_m"]),
        ("APE rotation rmse = ate_rotation_rmse_deg", ape["rotation_deg"]["rmse"],
         scored["ate_rotation_rmse_deg"]),
        ("drift final = drift_final_pct", frames["drift"]["final_pct"], scored["drift_final_pct"]),
        ("drift mean = drift_mean_pct", frames["drift"]["mean_pct"], scored["drift_mean_pct"]),
        ("path = path_length_m", frames["drift"]["path_length_m"], scored["path_length_m"]),
        ("RPE 1 m mean * 100 = rpe_1m.translation_pct",
         metres["rpe"]["translation_m"]["mean"] * 100, scored["rpe_1m"]["translation_pct"]),
        ("RPE 1 m rotation mean = rpe_1m.rotation_deg_per_m",
         metres["rpe"]["rotation_deg"]["mean"], scored["rpe_1m"]["rotation_deg_per_m"]),
        ("APE rmse = numpy's", ape["translation_m"]["rmse"], mine["ape_rmse"]),
        ("APE max = numpy's", ape["translation_m"]["max"], mine["ape_max"]),
        ("APE std = numpy's", ape["translation_m"]["std"], mine["ape_std"]),
        ("APE median = numpy's", ape["translation_m"]["median"], mine["ape_median"]),
        ("APE rotation rmse = numpy's", ape["rotation_deg"]["rmse"], mine["ape_rotation_rmse"]),
        ("RPE 1 frame rmse = numpy's", rpe["translation_m"]["rmse"], mine["rpe_rmse"]),
        ("RPE 1 frame max = numpy's", rpe["translation_m"]["max"], mine["rpe_max"]),
    ]
    failed = 0
    for what, got, expected in comparisons:
        # The files hold 9 decimals; metrics.json was scored on the poses before they were written.
        ok = abs(got - expected) <= 1e-6 * abs(expected) + 1e-10
        print("%-50s %.9g vs %.9g %s" % (what, got, expected, "ok" if ok else "DIFFERS"))
        failed += not ok
    for png in ("trajectories", "translation_errors", "rotation_errors"):
        if not os.path.isfile(os.path.join(eval_out, "eval", png + ".png")):
            print("missing figure eval/%s.png" % png)
            failed += 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
