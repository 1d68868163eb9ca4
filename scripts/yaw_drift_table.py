#!/usr/bin/python3
"""Where the state estimate's heading drifts in a run (issue 13's delivery): the EKF's yaw and
horizontal position error against the truth (log.csv `yaw_rad` / `est_yaw_rad`, `base_x_m` /
`est_base_x_m`, ...) at the given times, and the yaw error's change over each interval between
them with its mean rate.

usage: scripts/yaw_drift_table.py RUN_DIR T1 T2 [T3 ...]
"""
import csv
import math
import sys
from pathlib import Path


def wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def main() -> int:
    if len(sys.argv) < 4:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    log = Path(sys.argv[1]) / "log.csv"
    if not log.is_file():
        print(f"{log}: not found (run the scenario with --out first)", file=sys.stderr)
        return 2
    times = sorted(float(t) for t in sys.argv[2:])
    rows = {}
    with log.open() as f:
        reader = csv.DictReader(f)
        k = 0
        for row in reader:
            t = float(row["t_s"])
            while k < len(times) and t >= times[k]:
                rows[times[k]] = row
                k += 1
            if k == len(times):
                break
    print("| t (s) | yaw error (rad) | change since the previous (rad) | mean rate (mrad/s) | position error (m) |")
    print("| --- | --- | --- | --- | --- |")
    prev = None
    for t in times:
        r = rows.get(t)
        if r is None:
            print(f"| {t:.1f} | past the log's end | | | |")
            continue
        e = wrap(float(r["est_yaw_rad"]) - float(r["yaw_rad"]))
        dp = math.hypot(float(r["est_base_x_m"]) - float(r["base_x_m"]), float(r["est_base_y_m"]) - float(r["base_y_m"]))
        if prev is None:
            print(f"| {t:.1f} | {e:.4f} | | | {dp:.3f} |")
        else:
            d = e - prev[1]
            print(f"| {t:.1f} | {e:.4f} | {d:+.4f} | {1000.0 * d / (t - prev[0]):+.2f} | {dp:.3f} |")
        prev = (t, e)
    return 0


if __name__ == "__main__":
    sys.exit(main())
