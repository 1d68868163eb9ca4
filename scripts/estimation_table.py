#!/usr/bin/env python3
"""Runs every locomotion scenario on its estimator (the EKF by default) and on ground truth
and prints the Markdown table of docs/estimation.md. Usage, from the repository root after a
build:  python3 scripts/estimation_table.py [build/alphred]"""
import json
import os
import subprocess
import sys
import tempfile

SCENARIOS = ["mpc_trot", "mpc_flying_trot", "mpc_fast_trot", "mpc_push", "mpc_heavy_trot_swing_true",
             "mpc_heavy_trot_swing_false", "mpc_heavy_amble_swing_true", "mpc_heavy_amble_swing_false",
             "mpc_trot_low_friction", "mpc_contact_faults", "pd_trot_turn", "pd_trot_fast", "pd_blocks",
             "pd_slope", "stand"]


def run(binary, path, out):
    subprocess.run([binary, "run", path, "--out", out, "--quiet"], check=False, capture_output=True)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def with_ground_truth(src, dst):
    lines = [l for l in open(src) if not l.startswith("estimator:")]
    text = "".join(lines).replace("robot: alphred2", "robot: " + os.path.abspath("robots/alphred2"))
    open(dst, "w").write(text + "estimator: ground_truth\n")


def fmt(v, f="%.3f"):
    return "-" if v is None else f % v


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "build/alphred"
    tmp = tempfile.mkdtemp(prefix="alphred_est_")
    print("| scenario | estimator | fell | tracking RMSE | tracking, ground truth | velocity RMSE | roll/pitch RMSE | drift | NEES (9) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name in SCENARIOS:
        path = os.path.join("scenarios", name + ".yaml")
        est = run(binary, path, os.path.join(tmp, name))
        gt_path = os.path.join(tmp, name + "_gt.yaml")
        with_ground_truth(path, gt_path)
        gt = run(binary, gt_path, os.path.join(tmp, name + "_gt"))
        e = est.get("estimation", {})
        drift = e.get("position_drift_per_m")
        print("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            name, e.get("estimator", "?"), "**yes**" if est["fell"] else "no", fmt(est["velocity_tracking_rmse_mps"]),
            fmt(gt["velocity_tracking_rmse_mps"]), fmt(e.get("velocity_rmse_mps")), fmt(e.get("roll_pitch_rmse_rad"), "%.4f"),
            "-" if drift is None or est["distance_m"] < 1.0 else "%.2f %%" % (100 * drift), fmt(e.get("nees_mean"), "%.1f")))


if __name__ == "__main__":
    main()
