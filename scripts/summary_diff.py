#!/usr/bin/env python3
"""How much a change moved every scenario's figures: after scripts/compare_runs.py OLD NEW
(which reports *that* runs differ), prints one Markdown row per scenario with the main
summary.json figures of out/compare/old/<name> and out/compare/new/<name> side by side and
the largest relative change among them.

    /usr/bin/python3 scripts/summary_diff.py [out/compare]
"""
import json
import sys
from pathlib import Path

FIELDS = [("fell", "fell"), ("distance_m", "distance (m)"), ("mean_speed_mps", "speed (m/s)"),
          ("velocity_tracking_rmse_mps", "v RMSE (m/s)"), ("yaw_rate_tracking_rmse_radps", "yaw-rate RMSE (rad/s)"),
          ("max_abs_roll_rad", "max roll (rad)"), ("max_abs_pitch_rad", "max pitch (rad)"),
          ("cost_of_transport", "CoT")]


def fmt(v):
    if isinstance(v, bool):
        return "yes" if v else "no"
    if v is None:
        return "-"
    return "%.3f" % v


def main():
    base = Path(sys.argv[1] if len(sys.argv) > 1 else "out/compare")
    print("| scenario | " + " | ".join(label + " old / new" for _, label in FIELDS) + " | largest change |")
    print("|" + " --- |" * (len(FIELDS) + 2))
    for old_dir in sorted((base / "old").iterdir()):
        new_dir = base / "new" / old_dir.name
        try:
            old = json.loads((old_dir / "summary.json").read_text())
            new = json.loads((new_dir / "summary.json").read_text())
        except (OSError, ValueError):
            print("| %s | (no pair of summaries) |" % old_dir.name)
            continue
        cells, worst = [], 0.0
        for key, _ in FIELDS:
            a, b = old.get(key), new.get(key)
            cells.append("%s / %s" % (fmt(a), fmt(b)))
            if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
                scale = max(abs(a), 1e-3)
                worst = max(worst, abs(b - a) / scale)
            elif a != b:
                worst = float("inf")
        print("| %s | %s | %s |" % (old_dir.name, " | ".join(cells), "%.1f %%" % (100 * worst) if worst != float("inf") else "fell changed"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
