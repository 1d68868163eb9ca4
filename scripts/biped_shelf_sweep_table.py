#!/usr/bin/python3
"""The biped shelf pick over a sweep's runs (issue 13): one row per run of `alphred sweep
sweeps/biped_shelf_pick.yaml`, from each run's summary.json tasks[0] (the biped's check before
contact, tasks[0].grasp) and packages[0]; the hold rate: the pick refused before contact, the box
within 2 mm of where the scenario put it, and no fall.

usage: scripts/biped_shelf_sweep_table.py out/sweeps/biped_shelf_pick
"""
import math
import sys

from sweep_runs import runs_or_exit


def main() -> int:
    runs_list = runs_or_exit(__doc__)
    print("| run | values | fell | status | reason | window (m) | box along u (m) | faced foot (m) | box moved (mm) | held |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    runs = held = 0
    for entry, values, s in runs_list:
        runs += 1
        if s is None:
            print(f"| {entry['run']} | {values} | - | no summary | | | | | | no |")
            continue
        task = s["tasks"][0]
        g = task.get("grasp", {})
        start = entry["values"].get("packages[0].pos[0]")
        end = s["packages"][0]["pos_m"] if s.get("packages") else None
        moved = "-"
        ok_moved = False
        if end is not None:
            x0 = start if start is not None else end[0]
            # The box starts at (x0, 0.523259, 1.09) (scenarios/biped_shelf_pick.yaml).
            d = math.dist(end, [x0, 0.523259, 1.09])
            moved = f"{1000 * d:.2f}"
            ok_moved = d < 0.002
        before = task["status"] == "refused" and "refused before contact" in task["reason"]
        ok = before and ok_moved and not s["fell"]
        held += ok
        window = g.get("window_m", [])
        print(f"| {entry['run']} | {values} | {s['fell']} | {task['status']} | {task['reason']} | "
              f"{' - '.join(f'{w:.3f}' for w in window)} | {g.get('box_along_heading_m', float('nan')):.3f} | "
              f"{g.get('faced_foot_far_edge_m', float('nan')):.3f} | {moved} | {'yes' if ok else 'no'} |")
    print(f"\nheld {held} of {runs}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
