#!/usr/bin/python3
"""The belly pick over a sweep's runs (issue 13): one row per run of `alphred sweep
sweeps/manip_pick_box4*.yaml`, from each run's summary.json packages[0] and its first `pick` task
(and the `approach` before it, if any: its status and the box's placement lying, from the estimate,
off the pick's nominal one); the hold rate: the pick `ok` with the box latched on the back, upright,
and no fall. The slip watch
(task/slip_detector.h) beside 2 mu F / m g, the most the lift's grip can hold over the box's weight
(F the pads' mean D (5.1) force at the flex, of which the lift grips 0.95; m the truth's mass, mu
the run's `packages[0].friction` where the sweep varies it): of the runs lifted off, a trip where it
is at least 1.2 is a false alarm, none where it is at most 0.8 a missed slip.

usage: scripts/manip_sweep_table.py out/sweeps/manip_pick_box4
"""
import sys

from sweep_runs import runs_or_exit


def cm(v):
    return " x ".join(f"{100 * x:.2f}" for x in v) if v else "-"


def main() -> int:
    runs_list = runs_or_exit(__doc__)
    print("| run | seed | values | fell | approach | status | reason | scan size (cm) | truth (cm) | clamp cap (N m) | D (5.1) force (N) | "
          "mass estimate (kg) | 2 mu F / m g | slip watch | held |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    runs = scanned = clamped = held = 0
    holds = slips = false_alarms = caught = 0
    for entry, values, s in runs_list:
        runs += 1
        if s is None:
            print(f"| {entry['run']} | {entry['seed']} | {values} | - | - | no summary | | | | | | | | | |")
            continue
        task = next((t for t in s["tasks"] if t["type"] == "pick"), s["tasks"][0])
        approach = next((t for t in s["tasks"] if t["type"] == "approach"), None)
        approached = "-"
        if approach is not None:
            a = approach.get("estimate", {})
            approached = approach["status"]
            if "placement_error_along_m" in a:
                approached += (f" ({100 * a['placement_error_along_m']:+.1f} / {100 * a['placement_error_across_m']:+.1f} cm, "
                               f"{a['placement_error_yaw_deg']:+.1f} deg, {a['stops']} stops)")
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
        tripped = "grip slip detected" in task["reason"]
        friction = entry["values"].get("packages[0].friction")
        ratio = None
        if cap and friction is not None and task["truth"].get("mass_kg"):
            f_mean = sum(est["clamp_force_n"]) / len(est["clamp_force_n"])
            ratio = 2.0 * friction * f_mean / (task["truth"]["mass_kg"] * 9.81)
        lifted = "mass_kg_least_squares" in est   # the lift-off began (summary_json.cc)
        if ratio is not None and lifted and ratio >= 1.2:
            holds += 1
            false_alarms += 1 if tripped else 0
        elif ratio is not None and lifted and ratio <= 0.8:
            slips += 1
            caught += 1 if tripped else 0
        print(f"| {entry['run']} | {entry['seed']} | {values} | {s.get('fell')} | {approached} | {task['status']} | {task['reason']} | "
              f"{cm(size)} | {cm(task['truth'].get('size_m'))} | {cap if cap else '-'} | {force} | "
              f"{f'{mass:.3f}' if mass > 0 else '-'} | {f'{ratio:.2f}' if ratio is not None else '-'} | "
              f"{'tripped' if tripped else '-'} | {'yes' if ok else 'no'} |")
    print(f"\nscanned {scanned} of {runs}, clamped {clamped} of {runs}, held {held} of {runs} "
          f"(hold rate {100.0 * held / max(1, runs):.0f} %: latched on the back, upright, no fall)")
    print(f"slip watch, of the runs lifted off: tripped on {caught} of {slips} whose grip cannot hold the box "
          f"(2 mu F / m g <= 0.8); no false alarm on {holds - false_alarms} of {holds} whose grip holds it (>= 1.2)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
