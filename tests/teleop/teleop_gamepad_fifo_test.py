"""Teleop end to end with a gamepad (issue 14 acceptance): `alphred teleop --gamepad FIFO`
reads Linux joystick records (struct js_event: u32 time ms, s16 value, u8 type, u8 number)
that this test writes into a FIFO, as /dev/input/jsN would deliver them: the left shoulder
held as deadman, the left stick forward, the right stick to the left, A twice (gait), the
deadman released. The served robot walks forward, turns, gets the gait request, stops.
usage: teleop_gamepad_fifo_test.py ALPHRED SOURCE_DIR SCRATCH_DIR"""
import os
import shutil
import signal
import struct
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from teleop_e2e_util import Serve, check, check_drive, free_port, robot_state, wait_for  # noqa: E402

JS_BUTTON, JS_AXIS, JS_INIT = 0x01, 0x02, 0x80
LB, A = 4, 0                     # docs/teleop.md "Gamepad mapping"
AXIS_VX, AXIS_YAW = 1, 3

alphred, source, scratch = sys.argv[1:4]
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
port = free_port()
fifo = os.path.join(scratch, "js0")
os.mkfifo(fifo)
serve = Serve(alphred, os.path.join(source, "scenarios", "mpc_trot.yaml"), os.path.join(scratch, "out"), port)
client_out = open(os.path.join(scratch, "client.txt"), "w")
client = subprocess.Popen([alphred, "teleop", f"127.0.0.1:{port}", "--gamepad", fifo, "--connect-timeout", "60"],
                          stdout=client_out, stderr=subprocess.STDOUT)
start = time.monotonic()


def shown():
    with open(os.path.join(scratch, "client.txt")) as f:
        return robot_state(f.read()) or {}


try:
    pad = open(fifo, "wb", buffering=0)   # the client holds the read end open

    def event(kind, number, value):
        pad.write(struct.pack("<IhBB", int((time.monotonic() - start) * 1000), value, kind, number))

    for axis in range(6):
        event(JS_AXIS | JS_INIT, axis, 0)
    for button in range(11):
        event(JS_BUTTON | JS_INIT, button, 0)
    wait_for("the robot's first reply", lambda: shown().get("state"), 60)
    event(JS_BUTTON, LB, 1)
    event(JS_AXIS, AXIS_VX, -16384)       # half forward: vx = (0.5 - 0.1) / 0.9 * 1.0 m/s
    wait_for("the robot walking 0.6 m forward", lambda: shown().get("x", 0) > 0.6, 60)
    check(shown()["state"] == "active", "the robot reports the operator active")
    event(JS_AXIS, AXIS_YAW, -16384)      # right stick half left: turn left
    wait_for("the robot turning left by 0.4 rad", lambda: shown().get("yaw", 0) > 0.4, 60)
    for _ in range(2):                    # A twice: stand, then walk
        event(JS_BUTTON, A, 1)
        time.sleep(0.15)
        event(JS_BUTTON, A, 0)
        time.sleep(0.15)
    wait_for("the robot reporting the gait request 'walk'", lambda: shown().get("gait") == "walk", 10)
    event(JS_BUTTON, LB, 0)               # deadman released: stop
    wait_for("the robot stopped", lambda: shown().get("state") == "stopped" and abs(shown().get("vx", 1)) < 0.05, 60)
    time.sleep(1.0)
    client.send_signal(signal.SIGTERM)
    client.wait(timeout=10)
    pad.close()
    time.sleep(0.5)
finally:
    if client.poll() is None:
        client.kill()
    code, out = serve.stop()
print(out)
check(client.returncode == 0, f"the client quit cleanly (exit {client.returncode})")
check(code in (0, 130), f"serve ended cleanly (exit {code})")
s = serve.summary()
check(any(t["kind"] == "deadman_released" and t["t_s"] > 1.0 for t in s["safety_trips"]),
      "releasing the deadman is a deadman_released trip")
check_drive(s, serve.log(), "walk")
