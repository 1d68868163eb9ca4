#!/usr/bin/python3
"""The state estimate over a sweep of the mode tour (sweeps/mode_tour_seeds.yaml): per run the
EKF's final and largest horizontal position error and final yaw error against the truth
(log.csv `est_base_x_m` / `base_x_m`, `est_yaw_rad` / `yaw_rad`, ...), summary.json's NEES mean
and swing phases, whether the run held (scripts/mode_sweep_table.py's verdict: no fall, every
transition and task done) with every failed transition (not the safe stand's refusals that follow one), and whether it reached the caster roll
(a run left in a safe stand skips the rest of the tour, so its errors do not measure the whole
tour). The last lines count the runs within the bounds given, of all and of those that rolled.

usage: scripts/mode_tour_estimator_table.py SWEEP_DIR [POSITION_BOUND_M YAW_BOUND_RAD]
       (bounds default 0.05 m and 0.02 rad)
"""
import csv
import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from mode_sweep_table import verdict  # noqa: E402
from yaw_drift_table import wrap  # noqa: E402


def log_errors(log):
    """(final position error m, max position error m and its time s, final yaw error rad)."""
    with log.open() as f:
        reader = csv.reader(f)
        head = next(reader)
        col = {name: k for k, name in enumerate(head)}
        t, x, y, yaw = col["t_s"], col["base_x_m"], col["base_y_m"], col["yaw_rad"]
        ex, ey, eyaw = col["est_base_x_m"], col["est_base_y_m"], col["est_yaw_rad"]
        dp_max, t_max, dp, e_yaw = 0.0, 0.0, 0.0, 0.0
        for row in reader:
            dp = math.hypot(float(row[ex]) - float(row[x]), float(row[ey]) - float(row[y]))
            if dp > dp_max:
                dp_max, t_max = dp, float(row[t])
            e_yaw = wrap(float(row[eyaw]) - float(row[yaw]))
    return dp, dp_max, t_max, e_yaw


def main() -> int:
    if len(sys.argv) not in (2, 4):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    folder = Path(sys.argv[1])
    bound_p, bound_yaw = (float(sys.argv[2]), float(sys.argv[3])) if len(sys.argv) == 4 else (0.05, 0.02)
    manifest = folder / "manifest.jsonl"
    if not manifest.is_file():
        print(f"{manifest}: not found (run the sweep first)", file=sys.stderr)
        return 2
    rows = [json.loads(line) for line in manifest.read_text().splitlines() if line.strip()]
    print("| seed | held | rolled on the casters | final position error (m) | max position error (m) at t (s) "
          "| final yaw error (rad) | NEES mean (9) | swings |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    n_p = n_yaw = n_held = n = 0
    r_p = r_yaw = n_rolled = 0
    for r in rows:
        run = folder / r["dir"]
        summary, log = run / "summary.json", run / "log.csv"
        if not summary.is_file() or not log.is_file():
            print(f"| {r['seed']} | no summary.json or log.csv | | | | | |")
            continue
        s = json.loads(summary.read_text())
        ok, why = verdict(s)
        dp, dp_max, t_max, e_yaw = log_errors(log)
        est = s.get("estimation") or {}
        nees = est.get("nees_mean")
        swings = (s.get("contact_switch") or {}).get("swings")
        failed = ["%s -> %s at %.1f s: %s" % (t["from"], t["to"], t["t_start_s"], t.get("reason"))
                  for t in s.get("transitions", []) if not t.get("ok")]
        # The first failure of each mode change (a safe stand's later refusals follow from it).
        first = [f for f in failed if "in a safe stand after a failed transition" not in f]
        held = "yes" if ok else "no: " + ("; ".join(first or failed) if failed else why)
        rolled = any(m.get("mode") == "caster" for m in s.get("modes", []))
        print(f"| {r['seed']} | {held} | {'yes' if rolled else 'no'} | {dp:.4f} | {dp_max:.4f} at {t_max:.1f} | "
              f"{e_yaw:+.4f} | {'-' if nees is None else '%.2f' % nees} | {swings} |")
        n += 1
        n_held += ok
        n_p += dp < bound_p
        n_yaw += abs(e_yaw) < bound_yaw
        if rolled:
            n_rolled += 1
            r_p += dp < bound_p
            r_yaw += abs(e_yaw) < bound_yaw
    print(f"\nheld {n_held} / {n}; final position error < {bound_p} m: {n_p} / {n}; "
          f"|final yaw error| < {bound_yaw} rad: {n_yaw} / {n}")
    print(f"of the {n_rolled} that rolled on the casters: position < {bound_p} m {r_p}, |yaw| < {bound_yaw} rad {r_yaw}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
