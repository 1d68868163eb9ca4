#!/usr/bin/env python3
"""The old / new summary figures of every scenario that scripts/compare_runs.py ran.

    /usr/bin/python3 scripts/manip_compare_table.py [out/compare]

Reads <dir>/{old,new}/<scenario>/summary.json (compare_runs.py's outputs) and prints a Markdown
table: whether each run fell, its distance, velocity-tracking RMSE and tasks' status, old / new.
docs/manipulation.md "Effect on the existing scenarios" quotes it.
"""
import json
import sys
from pathlib import Path


def load(path):
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def tasks(summary):
    return ",".join(t.get("status", "?") for t in summary.get("tasks", [])) or "-"


def main():
    base = Path(sys.argv[1] if len(sys.argv) > 1 else "out/compare")
    old_dir, new_dir = base / "old", base / "new"
    if not new_dir.is_dir():
        print(f"manip_compare_table: no {new_dir} (run scripts/compare_runs.py first)", file=sys.stderr)
        return 2
    print("| scenario | fell | distance (m) | velocity RMSE (m/s) | tasks |")
    print("| --- | --- | --- | --- | --- |")
    falls = 0
    for d in sorted(p for p in new_dir.iterdir() if p.is_dir()):
        new, old = load(d / "summary.json"), load(old_dir / d.name / "summary.json")
        if new is None:
            print(f"| {d.name} | no new summary | | | |")
            continue
        old = old or {}
        falls += bool(new.get("fell"))
        print("| %s | %s / %s | %.3f / %.3f | %.4f / %.4f | %s / %s |" % (
            d.name, old.get("fell", "-"), new.get("fell"), old.get("distance_m", float("nan")), new.get("distance_m", float("nan")),
            old.get("velocity_tracking_rmse_mps", float("nan")), new.get("velocity_tracking_rmse_mps", float("nan")),
            tasks(old) if old else "-", tasks(new)))
    print(f"\n{falls} new run(s) fell")
    return 0


if __name__ == "__main__":
    sys.exit(main())
