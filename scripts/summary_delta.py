#!/usr/bin/env python3
"""One line per scenario with the summary figures a user reads, old -> new.

    /usr/bin/python3 scripts/summary_delta.py OLD_DIR NEW_DIR

OLD_DIR and NEW_DIR hold one `alphred run` output folder per scenario (compare_runs.py's
out/compare/{old,new})."""
import json
import sys
from pathlib import Path

FIELDS = ["fell", "distance_m", "mean_speed_mps", "velocity_tracking_rmse_mps", "yaw_rate_tracking_rmse_radps",
          "max_abs_roll_rad", "max_abs_pitch_rad", "min_base_height_m", "cost_of_transport"]


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip())
        return 2
    old, new = Path(sys.argv[1]), Path(sys.argv[2])
    print("%-28s %s" % ("scenario", "  ".join(FIELDS)))
    for d in sorted(old.iterdir()):
        a, b = d / "summary.json", new / d.name / "summary.json"
        if not (a.exists() and b.exists()):
            print("%-28s missing" % d.name)
            continue
        sa, sb = json.loads(a.read_text()), json.loads(b.read_text())
        cells = []
        for f in FIELDS:
            x, y = sa.get(f), sb.get(f)
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not isinstance(y, (int, float)):
                cells.append("%s->%s" % (x, y))
            else:
                cells.append("%.4g->%.4g" % (x, y))
        print("%-28s %s" % (d.name, "  ".join(cells)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
