#!/usr/bin/python3
"""What the approach leaves (issue 13, behavior/manip_approach.h), per run of
`alphred sweep sweeps/manip_pick_box4_approach*.yaml`: the box's placement as the pick sees it
(along the faced limb's heading u, across it, the clamped faces' yaw from the pads'), on the truth
and on the estimate, at the approach's end (lying), from each run's log.csv (base_* and est_base_*)
and the box's scenario pose (its sweep values; the box is untouched until the pick's scan), and
the sit's turn on the truth (the lie-down's request to the approach's end). The faced limb is
alphred2's front_left at 45 deg (robots/alphred2); the box's y faces are the clamped ones, as
scenarios/pick_box4_approach.yaml gives box 4. Then the mean and the largest magnitude of each.

usage: scripts/manip_approach_residual.py out/sweeps/manip_pick_box4_approach
"""
import csv
import math
import sys
from pathlib import Path

from sweep_runs import runs_or_exit

A_F = math.radians(45.0)


def placement(box, yaw_box, x, y, yaw):
    dx, dy = box[0] - x, box[1] - y
    c, s = math.cos(yaw), math.sin(yaw)
    xb, yb = c * dx + s * dy, -s * dx + c * dy
    along = xb * math.cos(A_F) + yb * math.sin(A_F)
    across = -xb * math.sin(A_F) + yb * math.cos(A_F)
    off = math.remainder(yaw_box - yaw - A_F, math.pi)   # the faces' normal (box y) off u's normal
    return along, across, math.degrees(off)


def main() -> int:
    root = Path(sys.argv[1]) if len(sys.argv) == 2 else None
    runs = runs_or_exit(__doc__)
    print("| run | seed | box yaw (deg) | box pos (m) | truth: along − d* / across (cm), yaw (deg) | "
          "estimate: the same | sit's turn, truth (deg) | pick |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    rows = []
    for entry, _values, s in runs:
        if s is None:
            continue
        approach = next((t for t in s["tasks"] if t["type"] == "approach"), None)
        pick = next((t for t in s["tasks"] if t["type"] == "pick"), None)
        lie = [t for t in s.get("transitions", []) if t["to"] == "caster"]
        if approach is None or approach["t_end_s"] is None or not lie:
            print(f"| {entry['run']} | {entry['seed']} | | | approach {approach['status'] if approach else '-'} | | | |")
            continue
        v = entry["values"]
        box = v.get("packages[0].pos") or s["packages"][0]["pos_m"]
        yaw_box = math.radians(v["packages[0].yaw_deg"])
        d = approach["estimate"]["box_distance_nominal_m"]
        at = {}
        with open(root / entry["dir"] / "log.csv") as f:
            for r in csv.DictReader(f):
                t = float(r["t_s"])
                if "lie" not in at and t >= lie[0]["t_start_s"]:
                    at["lie"] = r
                if t >= approach["t_end_s"]:
                    at["end"] = r
                    break
        e = at["end"]
        tr = placement(box, yaw_box, float(e["base_x_m"]), float(e["base_y_m"]), float(e["yaw_rad"]))
        es = placement(box, yaw_box, float(e["est_base_x_m"]), float(e["est_base_y_m"]), float(e["est_yaw_rad"]))
        sit = math.degrees(math.remainder(float(e["yaw_rad"]) - float(at["lie"]["yaw_rad"]), 2 * math.pi))
        rows.append((tr[0] - d, tr[1], tr[2], es[0] - d, es[1], es[2], sit))
        print(f"| {entry['run']} | {entry['seed']} | {v['packages[0].yaw_deg']} | {box[:2]} | "
              f"{100 * (tr[0] - d):+.2f} / {100 * tr[1]:+.2f}, {tr[2]:+.2f} | {100 * (es[0] - d):+.2f} / {100 * es[1]:+.2f}, {es[2]:+.2f} | "
              f"{sit:+.2f} | {pick['status'] if pick else '-'} |")
    if rows:
        names = ["truth along (cm)", "truth across (cm)", "truth yaw (deg)", "estimate along (cm)",
                 "estimate across (cm)", "estimate yaw (deg)", "sit's turn (deg)"]
        scale = [100, 100, 1, 100, 100, 1, 1]
        print()
        for k, name in enumerate(names):
            xs = [r[k] * scale[k] for r in rows]
            print(f"{name}: mean {sum(xs) / len(xs):+.2f}, largest magnitude {max(xs, key=abs):+.2f} ({len(xs)} runs)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
