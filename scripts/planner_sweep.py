#!/usr/bin/env python3
"""Runs the two planner acceptance scenarios (scenarios/nlp_obstacle.yaml,
scenarios/zmp_cinder_block.yaml) over seeds and estimators and prints the Markdown table of
docs/planning.md "Robustness". Usage, from the repository root after a build:
    python3 scripts/planner_sweep.py [build/alphred] [first_seed last_seed]
(SWEEP_SCENARIOS=nlp_obstacle and SWEEP_ESTIMATORS=ekf,ukf narrow it; SWEEP_EXTRA, a line of YAML,
is appended to every file, e.g. SWEEP_EXTRA='ground: {contact_time_constant_s: 0.02}').
Two runs at a time (the machines have two cores); about 2 s of wall time per run."""
import json
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

SCENARIOS = [n for n in os.environ.get("SWEEP_SCENARIOS", "nlp_obstacle,zmp_cinder_block").split(",")]
ESTIMATORS = [e for e in os.environ.get("SWEEP_ESTIMATORS", "ekf,ukf,ground_truth").split(",")]


def variant(src, dst, seed, estimator, extra=""):
    lines = [l for l in open(src) if not l.startswith(("estimator:", "seed:"))]
    text = "".join(lines).replace("robot: alphred2", "robot: " + os.path.abspath("robots/alphred2"))
    open(dst, "w").write(text + "seed: %d\nestimator: %s\n%s" % (seed, estimator, extra))


def run(binary, path, out):
    subprocess.run([binary, "run", path, "--out", out, "--quiet"], check=False, capture_output=True)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "build/alphred"
    first, last = (int(sys.argv[2]), int(sys.argv[3])) if len(sys.argv) > 3 else (1, 10)
    tmp = tempfile.mkdtemp(prefix="alphred_sweep_")
    jobs = []
    for name in SCENARIOS:
        for est in ESTIMATORS:
            for seed in range(first, last + 1):
                tag = "%s_%s_%d" % (name, est, seed)
                path = os.path.join(tmp, tag + ".yaml")
                variant(os.path.join("scenarios", name + ".yaml"), path, seed, est, os.environ.get("SWEEP_EXTRA", ""))
                jobs.append((name, est, seed, path, os.path.join(tmp, tag)))
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda j: (j, run(binary, j[3], j[4])), jobs))
    print("| scenario | estimator | seeds | no fall | falls (seed: time) | max abs roll, median over seeds | plans failed, total |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for name in SCENARIOS:
        for est in ESTIMATORS:
            rows = [(j, s) for j, s in results if j[0] == name and j[1] == est]
            falls = ["%d: %.1f s" % (j[2], s["fall_time_s"]) for j, s in rows if s["fell"]]
            rolls = sorted(s["max_abs_roll_rad"] for j, s in rows if not s["fell"])
            failed = sum(s.get("plans_failed", 0) for j, s in rows)
            print("| %s | %s | %d-%d | %d / %d | %s | %s | %d |" % (
                name, est, first, last, len(rows) - len(falls), len(rows), ", ".join(falls) or "-",
                "%.3f" % rolls[len(rolls) // 2] if rolls else "-", failed))


if __name__ == "__main__":
    main()
