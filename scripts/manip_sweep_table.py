#!/usr/bin/python3
"""The belly pick over a sweep's runs (issue 13): one row per run of `alphred sweep
sweeps/manip_pick_box4*.yaml`, from each run's summary.json tasks[0] and packages[0]; the hold
rate: the pick `ok` with the box latched on the back, upright, and no fall.

usage: scripts/manip_sweep_table.py out/sweeps/manip_pick_box4
"""
import sys

from sweep_runs import runs_or_exit


def cm(v):
    return " x ".join(f"{100 * x:.2f}" for x in v) if v else "-"


def main() -> int:
    runs_list = runs_or_exit(__doc__)
    print("| run | seed | values | fell | status | reason | scan size (cm) | truth (cm) | clamp cap (N m) | D (5.1) force (N) | "
          "mass estimate (kg) | held |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    runs = scanned = clamped = held = 0
    for entry, values, s in runs_list:
        runs += 1
        if s is None:
            print(f"| {entry['run']} | {entry['seed']} | {values} | - | no summary | | | | | | | |")
            continue
        task = s["tasks"][0]
        est = task.get("estimate", {})
        size = est.get("size_m")
        cap = est.get("clamp_torque_cap_nm", 0.0)
        scanned += 1 if size else 0
        clamped += 1 if cap else 0
        force = " / ".join(f"{f:.1f}" for f in est.get("clamp_force_n", [])) if cap else "-"
        mass = est.get("mass_kg_least_squares", -1.0)
        box = (s.get("packages") or [{}])[0]
        ok = task["status"] == "ok" and box.get("on_back") and box.get("upright") and not s.get("fell")
        held += 1 if ok else 0
        print(f"| {entry['run']} | {entry['seed']} | {values} | {s.get('fell')} | {task['status']} | {task['reason']} | "
              f"{cm(size)} | {cm(task['truth'].get('size_m'))} | {cap if cap else '-'} | {force} | "
              f"{f'{mass:.3f}' if mass > 0 else '-'} | {'yes' if ok else 'no'} |")
    print(f"\nscanned {scanned} of {runs}, clamped {clamped} of {runs}, held {held} of {runs} "
          f"(hold rate {100.0 * held / max(1, runs):.0f} %: latched on the back, upright, no fall)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
