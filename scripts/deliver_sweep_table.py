#!/usr/bin/python3
"""The delivery over a sweep's runs (issue 13): one row per run of `alphred sweep
sweeps/deliver_box4*.yaml`, from each run's summary.json tasks (pick, carry_to, drop) and
packages[0]; the hold rate: the three tasks `ok`, the box upright on the ground within 10 cm of the
target on the truth (tasks[2].truth.rest_miss_m), no fall. The drop's aim miss is where the drop
aims the box as it starts (the body lying where the carry and the sit left it) against the target,
on the estimate (tasks[2].estimate.aim_miss_m).

usage: scripts/deliver_sweep_table.py out/sweeps/deliver_box4_targets
"""
import sys

from sweep_runs import runs_or_exit

TOLERANCE_M = 0.10   # issue 13: the box rests within 10 cm of the target


def main() -> int:
    runs_list = runs_or_exit(__doc__)
    print("| run | seed | values | fell | pick | carry (miss on the estimate, m) | drop | drop's aim miss, estimate (m) | "
          "box at rest (m) | rest miss, truth (m) | upright | held |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    runs = held = 0
    misses = []
    for entry, values, s in runs_list:
        runs += 1
        if s is None:
            print(f"| {entry['run']} | {entry['seed']} | {values} | - | no summary | | | | | | | |")
            continue
        pick, carry, drop = (s["tasks"] + [{}, {}, {}])[:3]
        truth = drop.get("truth", {})
        miss = truth.get("rest_miss_m")
        rest = truth.get("rest_pos_m")
        carry_miss = carry.get("carry", {}).get("miss_m")
        aim_miss = drop.get("estimate", {}).get("aim_miss_m")   # where the drop aims as it starts
        ok = (pick.get("status") == "ok" and carry.get("status") == "ok" and drop.get("status") == "ok"
              and miss is not None and miss < TOLERANCE_M and truth.get("upright") and not truth.get("on_back")
              and not s.get("fell"))
        held += 1 if ok else 0
        if miss is not None:
            misses.append(miss)
        carry_text = f"{carry.get('status')}" + (f" ({carry_miss:.3f})" if carry_miss is not None else "")
        rest_text = ", ".join(f"{x:.3f}" for x in rest) if rest else "-"
        miss_text = f"{miss:.3f}" if miss is not None else "-"
        aim_text = f"{aim_miss:.3f}" if aim_miss is not None else "-"
        print(f"| {entry['run']} | {entry['seed']} | {values} | {s.get('fell')} | {pick.get('status')} | {carry_text} | "
              f"{drop.get('status')}: {drop.get('reason')} | {aim_text} | {rest_text} | {miss_text} | {truth.get('upright')} | "
              f"{'yes' if ok else 'no'} |")
    worst = f", worst rest miss {max(misses):.3f} m" if misses else ""
    print(f"\nheld {held} of {runs} (hold rate {100.0 * held / max(1, runs):.0f} %: every task ok, the box upright on "
          f"the ground within {TOLERANCE_M:.2f} m of the target on the truth, no fall){worst}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
