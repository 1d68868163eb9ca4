"""Lockstep over processes (issue 14 acceptance): every scenario of scenarios/ and of its
subfolders, run with
`runtime: {processes: true}` (the state estimator, the controller, and the MPC and the
trajectory planner where there is one, each in its own process over shared memory) and without, gives the same log.csv byte for byte and
the same summary.json (but for wall-clock figures), and leaves no shared-memory segment
behind.

usage: process_lockstep_test.py ALPHRED SOURCE_DIR SCRATCH_DIR [--full] [--only NAME,NAME]
  CI shortens each scenario of scenarios/ to 3 s (whole where it has events later than that);
  a subfolder's scenario (scenarios/table_5_1/: variations of one set-up) to 1 s past its last
  event (EVENT_TAIL_S); --full runs them all at their own duration; --only runs the named
  scenarios alone (file stems, a subfolder's as table_5_1/box4). A trajectory planner's plans/
  must match too, by value but for each plan's wall-clock solve_ms."""
import filecmp
import json
import os
import re
import shutil
import subprocess
import sys

import yaml

from shm_names import OwnSegments

alphred, source, scratch = sys.argv[1:4]
full = "--full" in sys.argv[4:]
only = set(sys.argv[sys.argv.index("--only") + 1].split(",")) if "--only" in sys.argv[4:] else None
MAX_DURATION_S = 3.0
# A subfolder holds variations of one set-up: scenarios/table_5_1*/ are D Table 5.1's boxes in
# pick_box4's scene, each a pick requested at 4.5 s of a 60 s run: whole, single and over
# processes, they cost ~18 min (boxes 1, 4 and inward-pads 8 measured: 39-83 s each on two shared
# cores), where CI's whole test run is ~9 min of 40. Each runs to this long after its last event (a
# command, task or disturbance t): a box refused at the request has run its whole task there,
# one whose pick goes on its check and the first second of its scan. The whole pick over
# processes is pick_box4.yaml's (scenarios/, run whole: its events are later than 3 s).
EVENT_TAIL_S = 1.0
WALL = {"wall_time_s", "real_time_factor", "cycle_us", "solve_us", "plan_solve_ms"}
PLAN_WALL = {"solve_ms"}   # a plan file's wall-clock figure (plans/plan_NNN.json)


def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if k not in WALL}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v


segments = OwnSegments()


def last_event_s(text):
    doc = yaml.safe_load(text)
    return max((float(e["t"]) for key in ("commands", "tasks", "disturbances") for e in doc.get(key) or []
                if isinstance(e, dict) and "t" in e), default=0.0)


def with_duration(text, limit_s):
    return re.sub(r"^duration_s:\s*([\d.]+)", lambda m: f"duration_s: {min(float(m.group(1)), limit_s)}", text,
                  flags=re.M)


def run(scenario, out):
    # Only the segments this run made count (shm_names.py).
    p = segments.popen([alphred, "run", scenario, "--out", out, "--quiet"], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    text, _ = p.communicate(timeout=900)
    return p.returncode, text, segments.left(p.pid)


shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
failures, checked = [], 0
scenarios_dir = os.path.join(source, "scenarios")
names = sorted(n for n in os.listdir(scenarios_dir) if n.endswith(".yaml"))
for folder in sorted(d for d in os.listdir(scenarios_dir) if os.path.isdir(os.path.join(scenarios_dir, d))):
    names += sorted(f"{folder}/{n}" for n in os.listdir(os.path.join(scenarios_dir, folder)) if n.endswith(".yaml"))
for name in names:
    original = open(os.path.join(scenarios_dir, name)).read()
    stem = name[:-5]
    if only is not None and stem not in only:
        continue
    file_stem = stem.replace("/", "__")
    if full:
        texts = [original]
    elif "/" in stem:
        texts = [with_duration(original, last_event_s(original) + EVENT_TAIL_S)]
    else:
        # Shortened to 3 s, unless the scenario has events later than that (exit 2): then whole.
        texts = [with_duration(original, MAX_DURATION_S), original]
    for text in texts:
        paths, outs, codes, logs = {}, {}, {}, {}
        for processes in (False, True):
            paths[processes] = os.path.join(scratch, f"{file_stem}_{'processes' if processes else 'single'}.yaml")
            with open(paths[processes], "w") as f:
                f.write(text + f"\nruntime: {{processes: {'true' if processes else 'false'}}}\n")
            outs[processes] = os.path.join(scratch, "out", f"{file_stem}_{processes}")
            codes[processes], logs[processes], leftovers = run(paths[processes], outs[processes])
            if leftovers:
                failures.append(f"{stem}: shared memory left behind: {leftovers}")
            if any(w in logs[processes] for w in ("MPC process", "estimator process", "controller process", "planner process")):
                failures.append(f"{stem}: {logs[processes].strip()}")
        if codes[False] != 2:
            break
    if "needs IPOPT" in logs[False] and "needs IPOPT" in logs[True]:
        print(f"{stem}: skipped, needs IPOPT (a build with -DALPHRED_WITH_IPOPT=OFF)")
        continue
    if codes[False] == 2 or codes[True] == 2:
        failures.append(f"{stem}: cannot run: {logs[False].strip()} {logs[True].strip()}")
        continue
    checked += 1
    if codes[False] != codes[True]:
        failures.append(f"{stem}: exit {codes[False]} single, {codes[True]} processes")
    a, b = (os.path.join(outs[p], "log.csv") for p in (False, True))
    if not (os.path.exists(a) and os.path.exists(b) and filecmp.cmp(a, b, shallow=False)):
        failures.append(f"{stem}: log.csv differs")
    missing = [p for p in (False, True) if not os.path.exists(os.path.join(outs[p], "summary.json"))]
    if missing:
        failures.append(f"{stem}: no summary.json ({'processes' if missing[0] else 'single'}, exit "
                        f"{codes[missing[0]]}): {logs[missing[0]].strip()}")
        print(f"{stem}: DIFFERENT", flush=True)
        continue
    sa, sb = (strip(json.load(open(os.path.join(outs[p], "summary.json")))) for p in (False, True))
    for s in (sa, sb):
        s.pop("scenario_file", None)
    if sa != sb:
        keys = [k for k in sa if sa.get(k) != sb.get(k)]
        failures.append(f"{stem}: summary.json differs in {keys}")
    plan_dirs = [os.path.join(outs[p], "plans") for p in (False, True)]
    plan_files = [sorted(os.listdir(d)) if os.path.isdir(d) else [] for d in plan_dirs]
    if plan_files[0] != plan_files[1]:
        failures.append(f"{stem}: plans/ differ: {len(plan_files[0])} files single, {len(plan_files[1])} processes")
    else:
        for f in plan_files[0]:
            pa, pb = ({k: v for k, v in json.load(open(os.path.join(d, f))).items() if k not in PLAN_WALL}
                      for d in plan_dirs)
            if pa != pb:
                failures.append(f"{stem}: plans/{f} differs in {[k for k in pa if pa.get(k) != pb.get(k)]}")
    print(f"{stem}: {'same' if not any(f.startswith(stem + ':') for f in failures) else 'DIFFERENT'}", flush=True)

print(f"{checked} scenarios checked")
if checked == 0:
    failures.append("no scenario found")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
