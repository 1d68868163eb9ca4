"""Teleop client killed (issue 14 acceptance: "teleop client killed -> stop within 0.5 s"),
end to end: `alphred serve --realtime --teleop` (the teleop server in its own process) driven by
`alphred teleop --keyboard` inside tmux; once the robot trots forward the client gets SIGKILL.
The reference time is the robot's own time in the last reply the client showed before the
kill (the kill comes after it, so the check is conservative): from then on the command in
log.csv must be zero within 0.5 s, the summary must name the operator_lost trip, and the body
must slow down without a fall. Every wait is bounded.
usage: teleop_client_killed_test.py ALPHRED SOURCE_DIR SCRATCH_DIR"""
import os
import signal
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from teleop_e2e_util import check, keyboard_client, robot_state, serve_for_keyboard, serve_until_done, wait_for  # noqa: E402

alphred, port, serve, tmux = serve_for_keyboard(sys.argv, "alphred_teleop_kill")
pane = tmux.pane
LIMIT_S = 0.5


def client_pid():
    """The `alphred teleop` process: the child of the pane's shell."""
    shell = tmux.pane_pid()
    with open(f"/proc/{shell}/task/{shell}/children") as f:
        kids = [int(p) for p in f.read().split()]
    for pid in kids:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            if b"teleop" in f.read():
                return pid
    return None


with serve_until_done(serve, tmux):
    tmux.start(keyboard_client(alphred, port, 60))
    x0 = wait_for("the robot's first reply", lambda: robot_state(pane()), 60)["x"]
    tmux.keys("k", "w", "w", "w", "w")
    wait_for("the robot commanded 0.4 m/s and 0.3 m on its way",
             lambda: (robot_state(pane()) or {}).get("cmd_vx", 0) > 0.35
             and (robot_state(pane()) or {}).get("x", x0) - x0 > 0.3, 60)
    pid = wait_for("the client's pid", client_pid, 10)
    state_before_kill = robot_state(pane())
    t_before_kill = state_before_kill["t"]
    os.kill(pid, signal.SIGKILL)
    time.sleep(3.0)
s = serve.summary()
log = serve.log()
lost = [t for t in s["safety_trips"] if t["kind"] == "operator_lost"]
check(len(lost) >= 1, "the killed client is an operator_lost trip")
t_lost = lost[0]["t_s"]
after = [i for i, t in enumerate(log["t_s"]) if t >= t_before_kill]
check(len(after) > 0, "the log goes on after the kill")
moving = [i for i in after if log["cmd_vx_mps"][i] != 0.0]
t_zero = log["t_s"][moving[-1] + 1] if moving else log["t_s"][after[0]]
check(all(log["cmd_vx_mps"][i] == 0.0 for i in after if log["t_s"][i] >= t_zero), "the command stays zero")
check(t_zero - t_before_kill <= LIMIT_S,
      f"zero command {t_zero - t_before_kill:.3f} s after the last reply before the kill (limit {LIMIT_S} s)")
n = 100   # the last 0.5 s at 200 Hz
speed = [abs(v) for v in log["vx_W_mps"][-n:]] + [abs(v) for v in log["vy_W_mps"][-n:]]
check(not s["fell"], "no fall")
check(sum(speed) / len(speed) < 0.1, f"the robot stopped (mean |v| {sum(speed) / len(speed):.3f} m/s)")
print(f"teleop client (pid {pid}) SIGKILLed after the reply at t = {t_before_kill:.3f} s (x {state_before_kill['x']:+.2f} m "
      f"from {x0:+.2f}, vx {state_before_kill['vx']:+.2f} m/s, cmd_vx {state_before_kill['cmd_vx']:+.2f}): operator_lost at "
      f"{t_lost:.3f} s, zero command at {t_zero:.3f} s ({1e3 * (t_zero - t_before_kill):.0f} ms after that reply; "
      f"limit 500 ms); mean |v| over the last 0.5 s {sum(speed) / len(speed):.3f} m/s; no fall")
