#!/usr/bin/env python3
"""Runs every scenario on two builds and compares what a user sees.

    /usr/bin/python3 scripts/compare_runs.py OLD_ALPHRED NEW_ALPHRED [SCENARIO.yaml ...]

For each scenario (default: every file under scenarios/) both binaries run it into
out/compare/{old,new}/<name>; then:
  - log.csv must be identical byte for byte;
  - every plans/*.json must hold the same values exactly (parsed, so that a writer's
    choice of digits for the same double does not count), but for its solve_ms;
  - summary.json must hold the old fields with the same values (fields only the new build
    writes are listed as extensions, not differences), but for wall-clock
    figures (wall_time_s, real_time_factor, every *_us and *_ms timing object);
    numbers are compared at the old writer's 9 significant digits.
Exit 0 when everything matches, 1 with one line per difference otherwise. The old
binary's outputs are reused when ALPHRED_COMPARE_KEEP_OLD=1 and they exist.
"""
import json
import os
import subprocess
import sys
from pathlib import Path

WALL_CLOCK_KEYS = {"wall_time_s", "real_time_factor", "cycle_us", "plan_solve_ms", "solve_us",
                   "formulate_us", "total_us", "solve_ms"}


NEW_FIELDS = set()


def strip_wall_clock(v, round9=True):
    if isinstance(v, dict):
        return {k: strip_wall_clock(x, round9) for k, x in v.items() if k not in WALL_CLOCK_KEYS}
    if isinstance(v, list):
        return [strip_wall_clock(x, round9) for x in v]
    if isinstance(v, float) and round9:
        return float(f"{v:.9g}")
    return v


def diff(a, b, path, out):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a:
                # An extension (a field the old build did not write) changes nothing that was
                # there: noted, not counted (DESIGN.md: extend, don't rename).
                NEW_FIELDS.add(f"{path}.{k}")
            elif k not in b:
                out.append(f"{path}.{k}: only in old")
            else:
                diff(a[k], b[k], f"{path}.{k}", out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append(f"{path}: {len(a)} entries vs {len(b)}")
        for i, (x, y) in enumerate(zip(a, b)):
            diff(x, y, f"{path}[{i}]", out)
    elif a != b and not (isinstance(a, (int, float)) and isinstance(b, (int, float)) and float(a) == float(b)):
        out.append(f"{path}: {a!r} vs {b!r}")


def run(binary, scenario, out_dir):
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    r = subprocess.run([binary, "run", str(scenario), "--out", str(out_dir), "--quiet"],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return r.returncode, r.stdout.strip().splitlines()[-1:] if r.stdout.strip() else []


def main():
    if len(sys.argv) < 3:
        print(__doc__.strip())
        return 2
    old_bin, new_bin = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    root = Path(__file__).resolve().parent.parent
    scenarios = [Path(s) for s in sys.argv[3:]] or sorted((root / "scenarios").glob("*.yaml"))
    base = root / "out" / "compare"
    keep_old = os.environ.get("ALPHRED_COMPARE_KEEP_OLD") == "1"
    problems = []
    for sc in scenarios:
        name = sc.stem
        old_dir, new_dir = base / "old" / name, base / "new" / name
        if not (keep_old and (old_dir / "summary.json").exists()):
            rc_old, _ = run(old_bin, sc, old_dir)
        else:
            rc_old = None
        rc_new, tail = run(new_bin, sc, new_dir)
        found = []
        if not (old_dir / "log.csv").exists():
            print(f"{name}: no old output (the old build cannot run it)")
            problems.append(f"{name}: no old output")
            continue
        if rc_old is not None and rc_old != rc_new:
            found.append(f"exit {rc_old} vs {rc_new} {tail}")
        for rel in ["log.csv"] + sorted(str(p.relative_to(old_dir)) for p in old_dir.glob("plans/*.json")):
            a, b = old_dir / rel, new_dir / rel
            if not b.exists():
                found.append(f"{rel}: missing in new")
            elif rel == "log.csv":
                if a.read_bytes() != b.read_bytes():
                    found.append(f"{rel}: differs")
            else:
                before = len(found)
                diff(strip_wall_clock(json.loads(a.read_text()), False),
                     strip_wall_clock(json.loads(b.read_text()), False), rel, found)
                del found[before + 3:]   # the first few differences of a plan are enough
        new_plans = {str(p.relative_to(new_dir)) for p in new_dir.glob("plans/*.json")}
        old_plans = {str(p.relative_to(old_dir)) for p in old_dir.glob("plans/*.json")}
        for rel in sorted(new_plans - old_plans):
            found.append(f"{rel}: only in new")
        try:
            sa = strip_wall_clock(json.loads((old_dir / "summary.json").read_text()))
            sb = strip_wall_clock(json.loads((new_dir / "summary.json").read_text()))
            sa.pop("scenario_file", None), sb.pop("scenario_file", None)
            diff(sa, sb, "summary", found)
        except (OSError, ValueError) as e:
            found.append(f"summary.json: {e}")
        status = "same" if not found else "DIFFERENT"
        print(f"{name}: {status}")
        problems += [f"{name}: {f}" for f in found]
    for p in problems[:200]:
        print(p)
    if NEW_FIELDS:
        print("fields only the new build writes (extensions, not differences): " + ", ".join(sorted(NEW_FIELDS)))
    print(f"{len(scenarios) - len({p.split(':')[0] for p in problems})} of {len(scenarios)} scenarios identical")
    return 0 if not problems else 1


if __name__ == "__main__":
    sys.exit(main())
