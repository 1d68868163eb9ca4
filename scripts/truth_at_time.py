#!/usr/bin/python3
"""Where each run's robot stood at one time: the truth's base x, y (m) and yaw (rad) and the
estimate's yaw from log.csv (`base_x_m`, `base_y_m`, `yaw_rad`, `est_yaw_rad`; the first row at
or after T), and whether every transition of summary.json was ok. Used for mode_tour's tripod
entry (docs/estimation.md "Held feet read the turn": where the trot ended at 25 s).

usage: scripts/truth_at_time.py T_S RUN_DIR [RUN_DIR ...]
       (a sweep's runs: out/sweeps/NAME/runs/*)
"""
import csv
import json
import sys
from pathlib import Path


def main():
    if len(sys.argv) < 3:
        print(__doc__.strip())
        return 2
    t_want = float(sys.argv[1])
    print("| run | t (s) | base x (m) | base y (m) | yaw (rad) | estimated yaw (rad) | transitions ok |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for run in map(Path, sys.argv[2:]):
        with (run / "log.csv").open() as f:
            reader = csv.reader(f)
            col = {name: k for k, name in enumerate(next(reader))}
            row = next((r for r in reader if float(r[col["t_s"]]) >= t_want), None)
        if row is None:
            print("| %s | past the log's end |" % run)
            continue
        summary = json.loads((run / "summary.json").read_text())
        ok = all(t.get("ok") for t in summary.get("transitions", []))
        print("| %s | %.3f | %.3f | %.3f | %.3f | %.3f | %s |" % (
            run, float(row[col["t_s"]]), float(row[col["base_x_m"]]), float(row[col["base_y_m"]]),
            float(row[col["yaw_rad"]]), float(row[col["est_yaw_rad"]]), "yes" if ok else "no"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
