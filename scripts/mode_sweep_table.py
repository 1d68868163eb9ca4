#!/usr/bin/env python3
"""Hold rates of a mode sweep (sweeps/modes_*.yaml, docs/modes.md "Hold rates").

`alphred sweep` counts a run as held when the robot did not fall; a mode's run holds only when,
besides, every transition in summary.json's `transitions` completed (ok) and, for the tripod,
every task did. This reads each run's summary.json of a finished sweep and prints, per value
of each varied key, held / runs, and the runs that did not hold with why:

    /usr/bin/python3 scripts/mode_sweep_table.py out/sweeps/modes_caster [...]

With --transitions-only the tasks are not counted (sweeps/biped_shelf_exit_ekf.yaml measures
the biped's exit, and its pick is refused by design), and each transition's figures are listed:

    /usr/bin/python3 scripts/mode_sweep_table.py --transitions-only out/sweeps/biped_exit_ekf
"""
import json
import sys
from collections import defaultdict
from pathlib import Path


def verdict(summary, count_tasks=True):
    if summary.get("fell"):
        return False, "fell: %s" % summary.get("fall_reason")
    for t in summary.get("transitions", []):
        if not t.get("ok"):
            return False, "%s -> %s: %s" % (t["from"], t["to"], t.get("reason"))
    for task in summary.get("tasks", []) if count_tasks else []:
        if task.get("status") not in ("done", "ok", "completed"):
            return False, "task %s: %s" % (task.get("type"), task.get("status"))
    return True, ""


def table(folder, count_tasks=True):
    folder = Path(folder)
    rows = [json.loads(l) for l in (folder / "manifest.jsonl").read_text().splitlines() if l.strip()]
    per_value = defaultdict(lambda: [0, 0])
    held_all, failures, margins, transitions = 0, [], [], []
    for r in rows:
        path = folder / r["dir"] / "summary.json"
        if not path.exists():
            ok, why = False, "no summary.json (crashed or not run)"
            s = {}
        else:
            s = json.loads(path.read_text())
            ok, why = verdict(s, count_tasks)
        for t in s.get("transitions", []):
            if t.get("min_support_margin_m") is not None:
                margins.append(t["min_support_margin_m"])
        held_all += ok
        for key, value in r["values"].items():
            c = per_value[(key, json.dumps(value))]
            c[0] += ok
            c[1] += 1
        c = per_value[("seed", str(r["seed"]))]
        c[0] += ok
        c[1] += 1
        if not ok:
            failures.append((r["run"], r["seed"], r["values"], why))
        if not count_tasks:
            for t in s.get("transitions", []):
                if t.get("from") != t.get("to"):
                    m = t.get("min_support_margin_m")
                    transitions.append((t["from"], t["to"], t.get("ok"), t.get("t_end_s", 0.0) - t.get("t_start_s", 0.0),
                                        m if m is not None else float("nan")))
    print("%s: %d / %d held" % (folder.name, held_all, len(rows)), end="")
    print(", least transition margin %.3f m" % min(margins) if margins else "")
    keys = list(rows[0]["values"].keys()) + ["seed"] if rows else []
    for (key, value), (h, n) in sorted(per_value.items(), key=lambda kv: keys.index(kv[0][0])):
        print("  %-28s %-20s %d / %d" % (key, value, h, n))
    for run, seed, values, why in failures:
        print("  not held: run %d seed %d %s: %s" % (run, seed, json.dumps(values), why))
    for edge in sorted({(f, t) for f, t, _, _, _ in transitions}):
        rows_e = [(ok, d, m) for f, t, ok, d, m in transitions if (f, t) == edge]
        done = [(d, m) for ok, d, m in rows_e if ok]
        print("  %s -> %s: %d / %d ok" % (edge[0], edge[1], len(done), len(rows_e)), end="")
        if done:
            print(", %.1f-%.1f s, least margin %.3f-%.3f m" % (min(d for d, _ in done), max(d for d, _ in done),
                                                            min(m for _, m in done), max(m for _, m in done)))
        else:
            print()


def main():
    args = sys.argv[1:]
    count_tasks = "--transitions-only" not in args
    folders = [a for a in args if a != "--transitions-only"]
    if not folders:
        print(__doc__)
        return 2
    for f in folders:
        table(f, count_tasks)
    return 0


if __name__ == "__main__":
    sys.exit(main())
