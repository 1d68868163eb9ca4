#!/usr/bin/python3
"""Pronk robustness (issue 12 item 6): runs a pronk scenario over seeds x commanded velocities
x ground frictions and checks, from each run's log (ground-truth contact forces, fz_limb<i>_n),
that the robot did not fall and that every hop of the pronking window had a flight phase of at
least MIN_FLIGHT_S with all four feet off. Prints hold rates per value and overall.

  /usr/bin/python3 scripts/pronk_hops.py build/alphred [--seeds 1 5]

Each run: the dynamic stance, gait pronk (stance 0.25 s, flight 0.15 s), MPC, EKF, on flat
ground of the case's friction, its command ramped from --start on to the case's velocity (0.5 m/s^2 in 0.25 m/s steps, as
the pronk mode ramps its command), logged at 1 kHz.
A hop "had its flight" when no stretch of the window longer than 1.5 gait periods passes
without a flight of MIN_FLIGHT_S: a hop without one leaves a gap of two periods or more.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

MIN_FLIGHT_S = 0.05
RAMP_STEP = 0.25      # m/s (rad/s for the yaw rate)
RAMP_ACCEL = 0.5     # m/s^2
VELOCITIES = {   # name: (vx, vy, yaw_rate)
    "in_place": (0.0, 0.0, 0.0),
    "fwd_0.25": (0.25, 0.0, 0.0),
    "fwd_0.5": (0.5, 0.0, 0.0),
    "fwd_0.75": (0.75, 0.0, 0.0),
    "back_0.5": (-0.5, 0.0, 0.0),
    "side_0.3": (0.0, 0.3, 0.0),
    "turn_0.5": (0.3, 0.0, 0.5),
}
FRICTIONS = [0.4, 0.6, 1.0]


def ramp(t0, v):
    """The command from t0 on, in steps of RAMP_STEP every RAMP_STEP / RAMP_ACCEL s: the
    pronk mode's own ramp (PronkConfig::max_accel_mps2 = 0.5) as a piecewise-constant list."""
    n = max(1, int(max(abs(c) for c in v) / RAMP_STEP + 0.999))
    return [(t0 + j * RAMP_STEP / RAMP_ACCEL, tuple(c * (j + 1) / n for c in v)) for j in range(n)]


def flights(rows, t0, t1):
    out, start = [], None
    for r in rows:
        t = float(r["t_s"])
        if t < t0 or t > t1:
            continue
        air = all(float(r["fz_limb%d_n" % i]) == 0.0 for i in range(1, 5))
        if air and start is None:
            start = t
        if not air and start is not None:
            out.append((start, t))
            start = None
    return out


def check(log_path, t0, t1, period_s):
    rows = list(csv.DictReader(open(log_path)))
    fl = [f for f in flights(rows, t0, t1) if f[1] - f[0] >= MIN_FLIGHT_S - 1e-9]
    marks = [t0] + [f[0] for f in fl] + [t1]
    worst_gap = max(b - a for a, b in zip(marks, marks[1:]))
    return len(fl), worst_gap <= 1.5 * period_s, worst_gap


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--seeds", nargs=2, type=int, default=[1, 5])
    ap.add_argument("--duration", type=float, default=6.0)
    ap.add_argument("--start", type=float, default=1.0, help="the case's command starts here (s)")
    ap.add_argument("--stance", type=float, default=0.25)
    ap.add_argument("--flight", type=float, default=0.15)
    args = ap.parse_args()
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
    period = args.stance + args.flight
    tally = {}
    total = held = 0
    with tempfile.TemporaryDirectory() as tmp:
        for seed in range(args.seeds[0], args.seeds[1] + 1):
            for vname, (vx, vy, wz) in VELOCITIES.items():
                for mu in FRICTIONS:
                    name = "pronk_s%d_%s_mu%.1f" % (seed, vname, mu)
                    scn = os.path.join(tmp, name + ".yaml")
                    with open(scn, "w") as f:
                        f.write("name: %s\nrobot: %s/robots/alphred2\nduration_s: %g\nseed: %d\nmode: dynamic\n"
                                "gait: {name: pronk, stance_s: %g, swing_s: %g}\ncontroller: mpc\nestimator: ekf\n"
                                "ground: {friction: %g}\nlog_rate_hz: 1000\ncommands:\n  - {t: 0.0, vx: 0.0}\n"
                                % (name, root, args.duration, seed, args.stance, args.flight, mu))
                        for t, (cx, cy, cw) in ramp(args.start, (vx, vy, wz)):
                            f.write("  - {t: %g, vx: %g, vy: %g, yaw_rate: %g}\n" % (t, cx, cy, cw))
                    out = os.path.join(tmp, name)
                    p = subprocess.run([args.binary, "run", scn, "--out", out], capture_output=True, text=True)
                    ok = False
                    detail = "exit %d" % p.returncode
                    if p.returncode == 0:
                        s = json.load(open(os.path.join(out, "summary.json")))
                        n, every, gap = check(os.path.join(out, "log.csv"), 0.6, args.duration - 0.1, period)
                        ok = not s["fell"] and every
                        detail = "fell" if s["fell"] else "%d flights, longest gap %.2f s" % (n, gap)
                    total += 1
                    held += ok
                    for key in ("seed=%d" % seed, "velocity=" + vname, "friction=%.1f" % mu):
                        a, b = tally.get(key, (0, 0))
                        tally[key] = (a + ok, b + 1)
                    if not ok:
                        print("FAIL", name, detail)
    for key in sorted(tally):
        a, b = tally[key]
        print("%-20s %3d / %3d" % (key, a, b))
    print("all: %d / %d hold (no fall, every hop a flight >= %.2f s)" % (held, total, MIN_FLIGHT_S))
    return 0 if held == total else 1


if __name__ == "__main__":
    sys.exit(main())
