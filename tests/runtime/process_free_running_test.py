"""Free-running loops (issue 14 item 2, docs/runtime.md "Free-running loops"): `alphred serve
--realtime --processes --free-running` runs the estimator's, the controller's and the MPC's
processes each at its own rate on its own clock, reading the latest input; nothing waits for
them. This checks only that it runs and stays safe (no timing assertion; the figures are bench
figures): the MPC trot for 4 s ends without a fall or a simulation failure, every command
the log holds is finite, summary.json says free_running and gives each child's own loop
(clock: own, runs > 0); with the estimator's process SIGKILLed at 2 s the safety layer trips on
its heartbeat (the pid gone) and sits the robot down without a fall; --free-running without
--processes or --realtime is refused (exit 2); no shared-memory name is left behind.
usage: process_free_running_test.py ALPHRED SOURCE_DIR SCRATCH_DIR"""
import csv
import json
import math
import os
import shutil
import sys

from shm_names import OwnSegments

alphred, source, scratch = (os.path.abspath(a) for a in sys.argv[1:4])
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
TROT = open(os.path.join(source, "scenarios", "mpc_trot.yaml")).read().replace(
    "robot: alphred2", f"robot: {source}/robots/alphred2")
failures = 0


def check(cond, message):
    global failures
    print(("ok: " if cond else "FAIL: ") + message)
    failures += 0 if cond else 1


def scenario(name, extra=""):
    path = os.path.join(scratch, name + ".yaml")
    with open(path, "w") as f:
        f.write(TROT.replace("name: mpc_trot", f"name: {name}") + extra)
    return path


segments = OwnSegments()   # the serve processes this test starts, and their segments


def serve(name, extra="", flags=("--realtime", "--processes", "--free-running"), duration=4.0):
    out = os.path.join(scratch, name)
    cmd = [alphred, "serve", scenario(name, extra), *flags, "--duration", str(duration), "--out", out]
    r = segments.run(cmd, timeout=120)
    print(" ".join(cmd), "->", r.returncode)
    print(r.stdout[-2000:], r.stderr[-2000:])
    return r, out


def finite_log(out):
    with open(os.path.join(out, "log.csv")) as f:
        rows = list(csv.DictReader(f))
    cols = [k for k in rows[0] if k.startswith("tau_")]
    return len(rows) > 0 and cols and all(math.isfinite(float(row[k])) for row in rows for k in cols)


# The trot, free-running.
r, out = serve("free_trot")
check(r.returncode == 0, f"serve --free-running exit {r.returncode}")
s = json.load(open(os.path.join(out, "summary.json")))
check(s["runtime"]["free_running"] is True and s["runtime"]["controller_process"] is True,
      f"runtime: {s['runtime']}")
check(not s["fell"] and not s.get("simulation_failed", False), f"no fall, no failure (fell {s['fell']})")
check(s["safety"]["non_finite_commands"] == 0 if "safety" in s else True, "no non-finite command rejected")
check(finite_log(out), "every torque in log.csv finite")
for name in ("estimator", "controller", "mpc"):
    loop = s["loops"].get(name, {})
    check(loop.get("clock") == "own" and loop.get("runs", 0) > 0,
          f"loops.{name}: its own schedule, {loop.get('runs')} runs at {loop.get('rate_hz')} Hz "
          f"(nominal {loop.get('nominal_rate_hz')}), {loop.get('deadline_misses')} misses, "
          f"period error {loop.get('period_error_us')} us")
trips = s.get("safety_trips", [])
print("safety trips (free-running, this machine's load):", [(t["kind"], t["t_s"]) for t in trips])

# The estimator's process SIGKILLed at 2 s: the heartbeat trips, the robot sits, no fall.
r, out = serve("free_kill", "faults:\n  - {t: 2.0, type: kill, process: estimator}\n")
check(r.returncode == 0, f"serve --free-running with the estimator killed: exit {r.returncode}")
s = json.load(open(os.path.join(out, "summary.json")))
killed = s.get("killed_processes", [])
check(len(killed) == 1 and killed[0].get("pid", 0) > 0, f"killed_processes: {killed}")
if killed:
    try:
        os.kill(killed[0]["pid"], 0)
        gone = False
    except ProcessLookupError:
        gone = True
    check(gone, f"pid {killed[0]['pid']} gone")
kinds = [t["kind"] for t in s.get("safety_trips", [])]
check("estimator_heartbeat" in kinds or "estimate_stale" in kinds, f"tripped on the dead estimator: {kinds}")
check(not s["fell"], "no fall: the layer sat the robot down")
check(finite_log(out), "every torque in log.csv finite")

# Refused: free-running needs processes and the wall clock.
for flags, what in (((("--realtime", "--free-running")), "without --processes"),
                    ((("--processes", "--free-running")), "without --realtime")):
    r, _ = serve("bad_free", flags=flags, duration=0.5)
    check(r.returncode == 2 and "--free-running needs --realtime and --processes" in r.stderr,
          f"{what}: exit {r.returncode}, {r.stderr.strip()}")

left = segments.left()   # this test's serve processes' only (shm_names.py)
check(not left, f"no shared-memory name left: {left}")
print(f"{failures} failure(s)")
sys.exit(1 if failures else 0)
