"""`stall process: teleop` (issue 14): `alphred serve --realtime --teleop` on mpc_trot with the
teleop server's process stopped by a real SIGSTOP at 10 s for 1.5 s (SIGCONT after), while
`alphred teleop --keyboard` in tmux drives the robot forward at 0.4 m/s. The kernel must show
the server's process stopped ('T') in the stall and running after; the command in log.csv must
be zero within 0.5 s of the stall's start (the teleop rules: frames late by 3 periods ramp the
command down, 0.5 s without a frame stops), the body must slow down without a fall.
References: /proc/PID/stat, log.csv and summary.json (simulated time). Every wait is bounded.
usage: teleop_server_stalled_test.py ALPHRED SOURCE_DIR SCRATCH_DIR"""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from teleop_e2e_util import (check, children, keyboard_client, process_state, robot_state,  # noqa: E402
                             serve_for_keyboard, serve_until_done, wait_for)

STALL_T, STALL_S, LIMIT_S = 10.0, 1.5, 0.5
alphred, port, serve, tmux = serve_for_keyboard(
    sys.argv, "alphred_teleop_stall",
    f"faults:\n  - {{t: {STALL_T}, type: stall, process: teleop, duration_s: {STALL_S}}}\n")
pane = tmux.pane
seen_stopped, state_after, server_pid = False, "?", None
with serve_until_done(serve, tmux):
    tmux.start(keyboard_client(alphred, port, 60))
    wait_for("the robot's first reply", lambda: robot_state(pane()), 60)
    server_pid = wait_for("the teleop server's process (serve's only child)", lambda: (children(serve.proc.pid) or [None])[0], 10)
    tmux.keys("k", "w", "w", "w", "w")
    wait_for("the robot commanded 0.4 m/s", lambda: (robot_state(pane()) or {}).get("cmd_vx", 0) > 0.35, 60)
    check(robot_state(pane())["t"] < STALL_T - 1.0, f"driving before the stall (robot t {robot_state(pane())['t']:.2f} s)")
    # Until the robot's replies (they stop while the server is stopped) are 0.5 s past the stall.
    end = time.monotonic() + 120
    while time.monotonic() < end:
        state = process_state(server_pid)
        seen_stopped = seen_stopped or state == "T"
        if (robot_state(pane()) or {}).get("t", 0) > STALL_T + STALL_S + 0.5:
            state_after = state
            break
        time.sleep(0.05)
s = serve.summary()
log = serve.log()
stalls = s.get("stalled_processes", [])
check(len(stalls) == 1 and stalls[0]["process"] == "teleop" and stalls[0]["pid"] == server_pid
      and abs(stalls[0]["t_s"] - STALL_T) <= 0.0011 and abs(stalls[0]["resumed_s"] - STALL_T - STALL_S) <= 0.0011,
      f"summary.json: the server's process (pid {server_pid}) SIGSTOPped at {STALL_T} s, SIGCONT at {STALL_T + STALL_S} s: {stalls}")
check(seen_stopped, "the kernel showed the server's process stopped ('T') in the stall")
check(state_after not in ("T", "?"), f"running after the stall (state '{state_after}')")
t = log["t_s"]
before = [i for i in range(len(t)) if STALL_T - 0.5 <= t[i] < STALL_T]
check(all(log["cmd_vx_mps"][i] > 0.35 for i in before), "the operator's 0.4 m/s command held up to the stall")
stall = [i for i in range(len(t)) if STALL_T <= t[i] < STALL_T + STALL_S]
moving = [i for i in stall if log["cmd_vx_mps"][i] != 0.0]
check(len(moving) < len(stall), "the command reached zero in the stall")
t_zero = t[moving[-1] + 1] if moving else t[stall[0]]
check(all(log["cmd_vx_mps"][i] == 0.0 for i in stall if t[i] >= t_zero), "and stayed zero to the stall's end")
check(t_zero - STALL_T <= LIMIT_S, f"zero command {t_zero - STALL_T:.3f} s after the SIGSTOP (limit {LIMIT_S} s)")
trips = [x for x in s["safety_trips"] if x["kind"] in ("teleop_late", "teleop_timeout") and STALL_T <= x["t_s"] <= STALL_T + LIMIT_S]
check(any(x["kind"] == "teleop_timeout" for x in trips), f"the teleop rules' trips in the stall: {trips}")
tail = [i for i in stall if t[i] >= STALL_T + STALL_S - 0.25]
speed = sum(abs(log["vx_W_mps"][i]) + abs(log["vy_W_mps"][i]) for i in tail) / len(tail)
check(speed < 0.1, f"the robot stopped (mean |vx| + |vy| {speed:.3f} m/s over the stall's last 0.25 s)")
check(not s["fell"], "no fall")
late = min((x["t_s"] for x in trips if x["kind"] == "teleop_late"), default=float("nan"))
print(f"teleop server's process (pid {server_pid}) SIGSTOPped at {STALL_T:.3f} s for {STALL_S} s (state 'T' seen, "
      f"'{state_after}' after): teleop_late at {late:.3f} s, zero command at {t_zero:.3f} s "
      f"({1e3 * (t_zero - STALL_T):.0f} ms after the stop; limit 500 ms), mean |vx| + |vy| {speed:.3f} m/s over the "
      f"stall's last 0.25 s; no fall")
