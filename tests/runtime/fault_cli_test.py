"""Faults through the command line (issue 14 item 5): bad `faults:` entries are refused with
exit 2 naming the file, the key and the problem; `alphred run` with NaN injected into the
command counts the rejection in summary.json `safety_trips` (and no NaN reaches log.csv);
`alphred serve --processes` with the MPC killed, and with the estimator killed, sends that
process a real SIGKILL (the pid is gone afterwards) and the HAL-side safety layer trips on its
heartbeat (the estimator's read from shared memory) and sits the robot down; the same for the
controller's process; `serve --teleop` with the teleop loop killed SIGKILLs the teleop server's
process. No shared-memory name of this test's runs is left behind (tests/runtime/shm_names.py).
usage: fault_cli_test.py ALPHRED SOURCE_DIR SCRATCH_DIR"""
import csv
import json
import math
import os
import shutil
import socket
import sys

from shm_names import OwnSegments

alphred, source, scratch = (os.path.abspath(a) for a in sys.argv[1:4])
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
TROT = open(os.path.join(source, "scenarios", "mpc_trot.yaml")).read().replace("robot: alphred2", f"robot: {source}/robots/alphred2")
failures, passes = 0, 0
segments = OwnSegments()   # the alphred processes this test starts, and their segments


def check(cond, message):
    global failures, passes
    print(("ok: " if cond else "FAIL: ") + message)
    failures += 0 if cond else 1
    passes += 1 if cond else 0


def scenario(name, extra, duration=6.0):
    path = os.path.join(scratch, name + ".yaml")
    with open(path, "w") as f:
        f.write(TROT.replace("duration_s: 20.0", f"duration_s: {duration}").replace("name: mpc_trot", f"name: {name}") + extra)
    return path


def pid_gone(pid):
    """True when no process has this pid (a killed child that was reaped)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    return False


BAD = [
    ("faults:\n  - {t: 1.0, type: kill}\n", "faults[0].process", "required"),
    ("faults:\n  - {t: 1.0, type: kill, process: brain}\n", "faults[0].process", "unknown value 'brain'"),
    ("faults:\n  - {t: 1.0, type: stall, process: controller}\n", "faults[0].duration_s", "required"),
    ("faults:\n  - {t: 1.0, type: delay, stream: sensors, delay_s: 0.9}\n", "faults[0].delay_s", ""),
    ("faults:\n  - {t: 1.0, type: nan, stream: sensors}\n", "faults[0].stream", "unknown value 'sensors'"),
    ("faults:\n  - {t: 1.0, type: explode}\n", "faults[0].type", "unknown value 'explode'"),
    ("faults:\n  - {t: 1.0, type: kill, process: mpc, duration_s: 1}\n", "faults[0].duration_s", "stays dead"),
    ("faults:\n  - {t: 1.0, type: drop, stream: teleop, colour: red}\n", "colour", ""),
    ("sensors: {latency_s: -0.1}\n", "sensors.latency_s", ""),
]
for i, (extra, key, problem) in enumerate(BAD):
    path = scenario(f"bad{i}", extra)
    r = segments.run([alphred, "run", path, "--out", os.path.join(scratch, f"bad{i}")])
    check(r.returncode == 2 and path in r.stderr and key in r.stderr and problem in r.stderr,
          f"refused (exit {r.returncode}): {r.stderr.strip()}")

# NaN into the command at 3 s: rejected, counted, tripped; the motors never see it.
out = os.path.join(scratch, "nan")
r = segments.run([alphred, "run", scenario("nan", "faults:\n  - {t: 3.0, type: nan, stream: command}\n"), "--out", out])
print(r.stdout, r.stderr)
s = json.load(open(os.path.join(out, "summary.json")))
trips = [t for t in s["safety_trips"] if t["kind"] == "non_finite_command"]
check(len(trips) == 1 and abs(trips[0]["t_s"] - 3.0) <= 0.0011, f"one non_finite_command trip at 3.0 s: {trips}")
check(s["safety"]["non_finite_commands"] == 1, f"counted: {s['safety']['non_finite_commands']}")
check(s["faults"] == [{"t_s": 3.0, "type": "nan", "stream": "command", "duration_s": 0.0}], f"the fault echoed: {s['faults']}")
check(not s["fell"], "no fall: the layer sat the robot down")
with open(os.path.join(out, "log.csv")) as f:
    rows = list(csv.DictReader(f))
taus = [k for k in rows[0] if k.startswith("tau_limb")]
check(all(math.isfinite(float(r[k])) for r in rows for k in taus), "every applied torque in log.csv is finite")

# serve --processes, the MPC / the estimator killed at 2 s: a real SIGKILL of its process.
# The HAL's trip: the MPC's request unanswered for 40 ms (posted at 2.000 s or the next MPC
# period); the estimator's heartbeat unchanged for 20 ms after its last estimate (<= 2.000 s).
# The controller's: its counter unchanged for 20 ms after its last cycle (1.999 s, 1 kHz limb control).
for process, kind, lo, hi in (("mpc", "mpc_heartbeat", 2.04, 2.05), ("estimator", "estimator_heartbeat", 2.0175, 2.0211),
                              ("controller", "controller_heartbeat", 2.0185, 2.0211)):
    out = os.path.join(scratch, f"serve_kill_{process}")
    r = segments.run([alphred, "serve", scenario(f"serve_kill_{process}",
                                                 f"faults:\n  - {{t: 2.0, type: kill, process: {process}}}\n", 5.0),
                      "--processes", "--out", out], timeout=300)
    print(r.stdout, r.stderr)
    check(r.returncode == 0, f"serve ended (exit {r.returncode})")
    s = json.load(open(os.path.join(out, "summary.json")))
    killed = s.get("killed_processes", [])
    check(len(killed) == 1 and killed[0]["process"] == process and abs(killed[0]["t_s"] - 2.0) <= 0.0011,
          f"the {process} process was killed at 2 s: {killed}")
    if killed:
        check(pid_gone(killed[0]["pid"]), f"pid {killed[0]['pid']} no longer exists")
    hal = [t for t in s["safety_trips"] if t["kind"] == kind]
    check(len(hal) == 1 and lo < hal[0]["t_s"] <= hi, f"the HAL tripped on the {process}'s heartbeat: {hal}")
    check(s["safety"]["state"] == "sat" and not s["fell"], f"safe sit held, no fall ({s['safety']})")
    check(s["runtime"]["processes"] is True, "the loops ran in their own processes")
# serve --teleop: the teleop server in its own process, killed at 1 s by the fault: a real SIGKILL.
out = os.path.join(scratch, "serve_kill_teleop")
with socket.socket() as sock:
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
r = segments.run([alphred, "serve", scenario("serve_kill_teleop", "faults:\n  - {t: 1.0, type: kill, process: teleop}\n", 2.0),
                  "--realtime", "--teleop", str(port), "--out", out], timeout=300)
print(r.stdout, r.stderr)
check(r.returncode == 0, f"serve --teleop ended (exit {r.returncode})")
s = json.load(open(os.path.join(out, "summary.json")))
killed = [k for k in s.get("killed_processes", []) if k["process"] == "teleop"]
check(len(killed) == 1 and abs(killed[0]["t_s"] - 1.0) <= 0.0011, f"the teleop server's process was killed at 1 s: {killed}")
if killed:
    check(pid_gone(killed[0]["pid"]), f"pid {killed[0]['pid']} no longer exists")
check(not s["fell"] and "teleop" in s, "no fall; the teleop counters are in summary.json")
left = segments.left()   # this test's runs' only (shm_names.py)
check(not left, f"no shared-memory name of this test's runs left, the killed processes' included: {left}")
print(f"{passes} passed, {failures} failed")
sys.exit(1 if failures else 0)
