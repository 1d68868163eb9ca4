"""Shared pieces of the teleop end-to-end tests: a free port, `alphred serve` in the
background, a tmux session for the keyboard client, log.csv columns, the robot's state as the
client's status line shows it."""
import contextlib
import csv
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(what, predicate, timeout_s):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")


class Serve:
    """`alphred serve SCENARIO --realtime --teleop PORT` until stop()."""

    def __init__(self, alphred, scenario, out_dir, port, duration_s=120, processes=False):
        self.out_dir = out_dir
        self.proc = subprocess.Popen(
            [alphred, "serve", scenario, "--realtime", "--teleop", str(port), "--out", out_dir,
             "--duration", str(duration_s)] + (["--processes"] if processes else []),
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
        out, _ = self.proc.communicate(timeout=60)
        return self.proc.returncode, out

    def summary(self):
        with open(os.path.join(self.out_dir, "summary.json")) as f:
            return json.load(f)

    def log(self):
        with open(os.path.join(self.out_dir, "log.csv")) as f:
            rows = list(csv.DictReader(f))
        return {k: [float(r[k]) for r in rows] for k in rows[0]}


class Tmux:
    """A detached tmux session (the keyboard client's terminal): send-keys, capture-pane."""

    def __init__(self, name):
        self.session = f"{name}_{os.getpid()}"

    def run(self, *args):
        return subprocess.run(["tmux", *args], check=True, capture_output=True, text=True).stdout

    def start(self, command):
        self.run("new-session", "-d", "-s", self.session, "-x", "250", "-y", "12", command)

    def pane(self):
        return self.run("capture-pane", "-p", "-t", self.session)

    def keys(self, *k):
        self.run("send-keys", "-t", self.session, *k)

    def pane_pid(self):
        return int(self.run("display-message", "-p", "-t", self.session, "#{pane_pid}").strip())

    def kill(self):
        subprocess.run(["tmux", "kill-session", "-t", self.session], capture_output=True)


def serve_for_keyboard(argv, name, extra_yaml=""):
    """What the keyboard tests start with: ALPHRED SOURCE_DIR SCRATCH_DIR [--processes] from argv,
    the scratch folder made afresh, `alphred serve scenarios/mpc_trot.yaml --realtime --teleop`
    on a free port (with extra_yaml, e.g. a `faults:` block, appended to a copy of the
    scenario; with --processes the estimator, the MPC and the controller in their own
    processes), and the tmux session the client will run in. Returns (alphred, port, serve, tmux)."""
    alphred, source, scratch = argv[1:4]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    port = free_port()
    scenario = os.path.join(source, "scenarios", "mpc_trot.yaml")
    if extra_yaml:
        with open(scenario) as f:
            text = f.read().replace("robot: alphred2", f"robot: {os.path.abspath(source)}/robots/alphred2")
        scenario = os.path.join(scratch, "scenario.yaml")
        with open(scenario, "w") as f:
            f.write(text + extra_yaml)
    serve = Serve(alphred, scenario, os.path.join(scratch, "out"), port, processes="--processes" in argv[4:])
    return alphred, port, serve, Tmux(name)


@contextlib.contextmanager
def serve_until_done(serve, tmux):
    """The with-block drives a running serve; on leaving it (an exception too) serve is stopped
    with SIGINT, the tmux session killed and serve's output printed; after a block that ended
    normally, serve's exit is checked (0, or 130 for the SIGINT)."""
    try:
        yield
    finally:
        code, out = serve.stop()
        tmux.kill()
        print(out)
    check(code in (0, 130), f"serve ended cleanly (exit {code})")


def process_state(pid):
    """The state letter of /proc/PID/stat ('T': stopped), '?' when there is no such process."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            line = f.read()
    except OSError:
        return "?"
    return line[line.rfind(")") + 2]


def children(pid):
    """The pids of a process's children (every thread's)."""
    kids = []
    try:
        for task in os.listdir(f"/proc/{pid}/task"):
            with open(f"/proc/{pid}/task/{task}/children") as f:
                kids += [int(p) for p in f.read().split()]
    except OSError:
        pass
    return kids


def keyboard_client(alphred, port, linger_s):
    """The pane's command: the keyboard client, then a sleep that keeps its last lines readable."""
    return f"{alphred} teleop 127.0.0.1:{port} --keyboard --connect-timeout 60; sleep {linger_s}"


# The robot's part of the status line: "| robot t 3.43 x +0.75 y -0.04 yaw +0.01 vx +0.44 wz ... state gait walk"
ROBOT = re.compile(r"\| robot t +(?P<t>[-+\d.]+) x +(?P<x>[-+\d.]+) y +(?P<y>[-+\d.]+) yaw +(?P<yaw>[-+\d.]+) "
                   r"vx +(?P<vx>[-+\d.]+) wz +(?P<wz>[-+\d.]+) (?P<state>\w+).*? gait (?P<gait>\S+) cmd_vx +(?P<cmd_vx>[-+\d.]+)")


def robot_state(text):
    """The last robot state shown in text, as a dict of floats and strings, or None."""
    matches = list(ROBOT.finditer(text))
    if not matches:
        return None
    m = matches[-1].groupdict()
    return {k: (v if k in ("state", "gait") else float(v)) for k, v in m.items()}


def check(cond, message):
    if not cond:
        print("FAIL:", message)
        sys.exit(1)
    print("ok:", message)


def check_drive(serve_summary, log, gait_expected):
    """What both end-to-end tests expect of the run: walked forward, turned, the gait request
    arrived, stopped, no fall."""
    s = serve_summary
    check(not s["fell"], "the robot did not fall")
    t = s["teleop"]
    check(t["frames_ok"] > 40, f"frames arrived ({t['frames_ok']})")
    check(t["last_gait_request"] == gait_expected, f"gait request {t['last_gait_request']} == {gait_expected}")
    check(max(log["cmd_vx_mps"]) > 0.25, f"a forward command reached the stack (max cmd_vx {max(log['cmd_vx_mps']):.2f})")
    check(max(log["cmd_yaw_rate_radps"]) > 0.25, "a turn command reached the stack")
    dx = max(log["base_x_m"]) - log["base_x_m"][0]
    check(dx > 0.5, f"walked forward {dx:.2f} m")
    dyaw = max(log["yaw_rad"]) - log["yaw_rad"][0]
    check(dyaw > 0.25, f"turned {dyaw:.2f} rad")
    # Stopped: the last 0.5 s of the log commands nothing and the body barely moves.
    n = max(1, int(0.5 * 200))
    check(all(v == 0.0 for v in log["cmd_vx_mps"][-n:]) and all(v == 0.0 for v in log["cmd_yaw_rate_radps"][-n:]),
          "the command is zero at the end")
    speed = [abs(v) for v in log["vx_W_mps"][-n:]] + [abs(v) for v in log["vy_W_mps"][-n:]]
    check(sum(speed) / len(speed) < 0.1, f"the robot stopped (mean |v| {sum(speed) / len(speed):.3f} m/s)")
