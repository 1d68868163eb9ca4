#!/usr/bin/env python3
"""Hold rates of the omni <-> dynamic transitions (issue 12) over seeds, frictions and trot
directions: robust, not tuned.

    /usr/bin/python3 scripts/mode_transition_sweep.py build/alphred [SEEDS] [JOBS]

Runs scenarios/mode_omni_dynamic.yaml (omni -> dynamic, a trot, dynamic -> omni, on the EKF)
for every seed 1..SEEDS (default 4; the sensor noise), ground friction in {0.4 (D Table 4.1),
0.6, 1.0} and trot direction in {+x, -x, +y, -y} (0.4 m/s forward or back, 0.3 m/s sideways),
JOBS at a time (default 2), into out/mode_transition_sweep/. Prints one line per run and the
hold rates: a run holds when both transitions complete (summary.json transitions[].ok) and
the robot did not fall; also the smallest min_support_margin_m seen. Exit 0 when every run
holds, 1 otherwise.
"""
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

FRICTIONS = [0.4, 0.6, 1.0]
DIRECTIONS = {"+x": (0.4, 0.0), "-x": (-0.4, 0.0), "+y": (0.0, 0.3), "-y": (0.0, -0.3)}


def scenario(seed, mu, vx, vy):
    return f"""name: mode_sweep
robot: alphred2
duration_s: 24.0
seed: {seed}
ground: {{friction: {mu}}}
mode: omni
gait: {{name: trot, stance_s: 0.25, swing_s: 0.25}}
controller: mpc
estimator: ekf
commands:
  - {{t: 0.0, vx: 0.0, gait: stand}}
  - {{t: 1.0, mode: dynamic}}
  - {{t: 9.0, gait: trot, vx: {vx}, vy: {vy}}}
  - {{t: 13.0, vx: 0.0, vy: 0.0}}
  - {{t: 14.0, mode: omni}}
"""


def run(binary, root, robots, seed, mu, direction):
    vx, vy = DIRECTIONS[direction]
    d = root / f"s{seed}_mu{mu}_{direction.replace('+', 'p').replace('-', 'm')}"
    d.mkdir(parents=True, exist_ok=True)
    path = d / "scenario.yaml"
    path.write_text(scenario(seed, mu, vx, vy).replace("robot: alphred2", f"robot: {robots}/alphred2"))
    subprocess.run([binary, "run", str(path), "--out", str(d / "out"), "--quiet"], capture_output=True)
    try:
        s = json.loads((d / "out" / "summary.json").read_text())
    except (OSError, ValueError):
        return (seed, mu, direction, False, "no summary", float("nan"))
    ts = s.get("transitions", [])
    ok = len(ts) == 2 and all(t["ok"] for t in ts) and not s["fell"]
    why = "fell" if s["fell"] else "; ".join(f"{t['from']}->{t['to']}: {t['reason']}" for t in ts if not t["ok"])
    margins = [t["min_support_margin_m"] for t in ts if t["min_support_margin_m"] is not None]
    return (seed, mu, direction, ok, why, min(margins) if margins else float("nan"))


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    binary = os.path.abspath(sys.argv[1])
    seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 4
    jobs = int(sys.argv[3]) if len(sys.argv) > 3 else 2
    repo = Path(__file__).resolve().parent.parent
    root = Path("out/mode_transition_sweep")
    cases = [(s, mu, d) for s in range(1, seeds + 1) for mu in FRICTIONS for d in DIRECTIONS]
    with ThreadPoolExecutor(jobs) as pool:
        results = list(pool.map(lambda c: run(binary, root, repo / "robots", *c), cases))
    for seed, mu, d, ok, why, m in results:
        print(f"seed {seed:2d}  mu {mu:.1f}  {d}  {'holds' if ok else 'FAILS'}  min margin {m:.3f} m  {why}")
    print()
    for label, key in (("friction", 1), ("direction", 2)):
        for v in sorted({r[key] for r in results}, key=str):
            sub = [r for r in results if r[key] == v]
            print(f"{label} {v}: {sum(r[3] for r in sub)} of {len(sub)} hold")
    held = sum(r[3] for r in results)
    margins = [r[5] for r in results if r[5] == r[5]]
    print(f"all: {held} of {len(results)} hold; smallest min_support_margin_m {min(margins):.3f} m")
    return 0 if held == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
