#!/usr/bin/env python3
"""The caster roll's cost of transport against the trot's (issue 12, D 2.1: 0.55 against 2.6,
a ratio of 0.21). Both with summary.json's definition (sum over joints of the integral of
max(tau qd, 0), over m g distance; eval/run_metrics.h):
  - the roll: the 3 s at D's 2.1 m/s of tests/behavior/caster_mode_test.cc's acceptance run
    (MuJoCo + EKF, the same MetricsAccumulator over that window);
  - the trot: scenarios/pd_trot_turn.yaml (1.0 m/s, 0.5 rad/s, D 4.2.2), the whole run.
From the repository root after a build:

    /usr/bin/python3 scripts/caster_cot.py [build]
"""
import json
import re
import subprocess
import sys
from pathlib import Path


def main():
    build = Path(sys.argv[1] if len(sys.argv) > 1 else "build")
    test = subprocess.run([str(build / "tests/behavior/caster_mode_test"),
                           "--gtest_filter=CasterMode.SitsRollsAtDsSpeedTurnsStopsAndRisesOnTheEkf"],
                          capture_output=True, text=True)
    m = re.search(r"mean speed over 3 s ([0-9.]+) m/s, cost of transport ([0-9.]+)", test.stdout)
    if not m:
        print("caster_mode_test printed no figures:\n" + test.stdout[-2000:])
        return 1
    speed, roll = float(m.group(1)), float(m.group(2))
    out = Path("out/caster_cot/pd_trot_turn")
    subprocess.run([str(build / "alphred"), "run", "scenarios/pd_trot_turn.yaml", "--out", str(out), "--quiet"],
                   check=True)
    trot = json.loads((out / "summary.json").read_text())["cost_of_transport"]
    print("caster roll (3 s at %.2f m/s): cost of transport %.4f" % (speed, roll))
    print("pd_trot_turn (1.0 m/s trot):    cost of transport %.4f" % trot)
    print("ratio %.3f (D 2.1: 0.55 / 2.6 = %.3f; acceptance <= 0.21)" % (roll / trot, 0.55 / 2.6))
    return 0 if roll / trot <= 0.21 else 1


if __name__ == "__main__":
    sys.exit(main())
