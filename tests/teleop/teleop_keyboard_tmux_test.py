"""Teleop end to end (issue 14 acceptance): `alphred serve` driven by `alphred teleop --keyboard`
inside tmux (send-keys, capture-pane): the robot walks forward, turns, changes gait, stops.
Every wait is bounded; positions are read in simulated time, so a slow machine only slows it.
With --processes, serve runs the estimator, the MPC and the controller in their own processes
(the operator's gait request then crosses to the controller's process).
usage: teleop_keyboard_tmux_test.py ALPHRED SOURCE_DIR SCRATCH_DIR [--processes]"""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from teleop_e2e_util import (check, check_drive, keyboard_client, robot_state,  # noqa: E402
                             serve_for_keyboard, serve_until_done, wait_for)

alphred, port, serve, tmux = serve_for_keyboard(sys.argv, "alphred_teleop")
pane, keys = tmux.pane, tmux.keys

with serve_until_done(serve, tmux):
    tmux.start(keyboard_client(alphred, port, 30))
    wait_for("the robot's first reply", lambda: robot_state(pane()), 60)
    keys("k", "w", "w", "w", "w")
    wait_for("sending vx +0.40 with the deadman", lambda: "vx +0.40" in pane() and "DEADMAN" in pane(), 10)
    wait_for("the robot walking 0.6 m forward", lambda: (robot_state(pane()) or {}).get("x", 0) > 0.6, 60)
    check(robot_state(pane())["state"] == "active", "the robot reports the operator active")
    keys("q", "q", "q")
    wait_for("the robot turning left by 0.4 rad", lambda: (robot_state(pane()) or {}).get("yaw", 0) > 0.4, 60)
    keys("g")
    time.sleep(0.3)
    keys("g")
    wait_for("the robot reporting the gait request 'walk'", lambda: (robot_state(pane()) or {}).get("gait") == "walk", 10)
    keys("Space")
    wait_for("the robot slowing below 0.05 m/s", lambda: abs((robot_state(pane()) or {"vx": 1}).get("vx")) < 0.05
             and (robot_state(pane()) or {}).get("cmd_vx", 1) == 0.0, 60)
    time.sleep(1.0)
    keys("C-c")
    wait_for("the client to quit", lambda: "frames sent" in pane(), 10)
    time.sleep(1.0)
s = serve.summary()
processes = "--processes" in sys.argv[4:]
check(s["runtime"]["controller_process"] == processes, f"the controller in its own process: {processes}")
check(s["teleop"]["connections"] == 1 and s["teleop"]["malformed"] == 0, "one operator, nothing malformed")
check(any(t["kind"] == "operator_lost" for t in s["safety_trips"]), "the client quitting is an operator_lost trip")
check_drive(s, serve.log(), "walk")
