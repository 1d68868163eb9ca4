#!/usr/bin/python3
"""How an estimator change moved every scenario: after scripts/compare_runs.py OLD NEW, one
Markdown row per scenario of out/compare/{old,new}/<name> with the run's verdict
(scripts/mode_sweep_table.py's: no fall, every transition and task done) and summary.json's
`estimation` figures (final position error, final yaw drift, velocity RMSE, NEES mean) and
velocity tracking RMSE, old / new. The last line counts the runs that held in each.

    /usr/bin/python3 scripts/estimation_delta.py [out/compare]
"""
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from mode_sweep_table import verdict  # noqa: E402

ESTIMATION = [("final_position_error_m", "final position error (m)", "%.3f"),
              ("yaw_drift_rad", "yaw drift (rad)", "%+.4f"),
              ("velocity_rmse_mps", "velocity RMSE (m/s)", "%.4f"),
              ("nees_mean", "NEES", "%.2f")]


def fmt(spec, v):
    return "-" if v is None else spec % v


def main():
    base = Path(sys.argv[1] if len(sys.argv) > 1 else "out/compare")
    heads = ["held"] + [label for _, label, _ in ESTIMATION] + ["tracking RMSE (m/s)"]
    print("| scenario | " + " | ".join(h + " old / new" for h in heads) + " |")
    print("|" + " --- |" * (len(heads) + 1))
    held = [0, 0]
    for d in sorted((base / "old").iterdir()):
        a, b = d / "summary.json", base / "new" / d.name / "summary.json"
        if not (a.exists() and b.exists()):
            print("| %s | missing |" % d.name)
            continue
        old, new = json.loads(a.read_text()), json.loads(b.read_text())
        cells = []
        oks = []
        for k, s in enumerate((old, new)):
            ok, why = verdict(s)
            held[k] += ok
            oks.append("yes" if ok else "no (%s)" % why)
        cells.append(" / ".join(oks))
        for key, _, spec in ESTIMATION:
            cells.append(" / ".join(fmt(spec, s.get("estimation", {}).get(key)) for s in (old, new)))
        cells.append(" / ".join(fmt("%.4f", s.get("velocity_tracking_rmse_mps")) for s in (old, new)))
        print("| %s | %s |" % (d.name, " | ".join(cells)))
    print("\nheld: old %d, new %d" % tuple(held))
    return 0


if __name__ == "__main__":
    sys.exit(main())
