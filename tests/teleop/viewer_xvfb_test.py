"""`alphred view` under Xvfb (issue 14 item 6): a virtual display, the MuJoCo viewer in a real
GLFW window on it, screenshots with xwd (x11-apps), and the robot found in them: pixels of
the body's colour (robots/alphred2: rgba 0.85 0.55 0.15, orange; the floor is grey-blue)
near the middle of the window, where the viewer's camera looks at the body. The same
classifier on the display before the viewer starts finds none (the test can fail).
Then attached to a running serve (`alphred serve --realtime --view NAME`, `alphred view
--attach NAME`): the viewer reports the served time advancing, and the robot, walking in
the served run, moves on screen between two screenshots with `--fixed-camera`, and stays where
the in-place robot was on screen with the default camera, which follows it. The served robot trots a circle of
0.33 m radius about a point beside its start (vx 0.25 m/s, yaw rate 0.75 rad/s), so it stays
near where the viewer's fixed camera looks however late a loaded machine takes the screenshots
(a straight walk left the picture when a CI run's first shot came 3 s late).
Skips (exit 77, the reason printed) only when no display can be started.
usage: viewer_xvfb_test.py ALPHRED SOURCE_DIR SCRATCH_DIR"""
import itertools
import os
import shutil
import signal
import struct
import subprocess
import sys
import time

SKIP = 77
alphred, source, scratch = (os.path.abspath(a) for a in sys.argv[1:4])
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
W, H = 1280, 800   # the viewer's default window (render/viewer.h)


def read_xwd(path, stride=2):
    """Every stride-th pixel of every stride-th row of an XWD file (X11/XWDFile.h), as rows
    of (r, g, b) in 0..255."""
    data = open(path, "rb").read()
    f = struct.unpack(">25I", data[:100])
    header_size, version, depth, width, height = f[0], f[1], f[3], f[4], f[5]
    byte_order, bpp, bytes_per_line, ncolors = f[7], f[11], f[12], f[19]
    masks = f[14:17]
    assert version == 7 and bpp in (24, 32), f"unexpected XWD: version {version}, {bpp} bits per pixel, depth {depth}"
    off = header_size + 12 * ncolors
    shifts = [(m & -m).bit_length() - 1 for m in masks]
    step = bpp // 8
    rows = []
    for y in range(0, height, stride):
        line = data[off + y * bytes_per_line: off + y * bytes_per_line + width * step]
        row = []
        for x in range(0, width, stride):
            b = line[x * step: x * step + step]
            v = int.from_bytes(b, "little" if byte_order == 0 else "big")
            row.append(tuple((v & m) >> s for m, s in zip(masks, shifts)))
        rows.append(row)
    return rows


def orange(p):
    r, g, b = p
    return r > 150 and r - b > 90 and g > 0.35 * r and g < 0.85 * r


def find_robot(rows, stride=2):
    """Count, centroid and bounding box (in screen pixels) of body-coloured pixels among the
    sampled ones (rows as read_xwd(path, stride) gives them)."""
    n, sx, sy = 0, 0, 0
    box = [10 ** 9, 10 ** 9, -1, -1]
    for j, row in enumerate(rows):
        for i, p in enumerate(row):
            x, y = i * stride, j * stride
            if orange(p):
                n += 1
                sx += x
                sy += y
                box = [min(box[0], x), min(box[1], y), max(box[2], x), max(box[3], y)]
    return n, (sx / n, sy / n) if n else None, box


def shot(display, name):
    """A screenshot's file (parse it later: taking it is fast, reading it in Python is not)."""
    path = os.path.join(scratch, name + ".xwd")
    subprocess.run(["xwd", "-root", "-silent", "-display", display, "-out", path], check=True, timeout=30)
    return path


def robot_in(path):
    return find_robot(read_xwd(path))


if not shutil.which("Xvfb") or not shutil.which("xwd"):
    print("SKIP: no display can start: Xvfb or xwd missing (scripts/setup.sh installs xvfb and x11-apps)")
    sys.exit(SKIP)
display, xvfb = None, None
for n in range(90 + os.getpid() % 50, 200):
    if os.path.exists(f"/tmp/.X11-unix/X{n}") or os.path.exists(f"/tmp/.X{n}-lock"):
        continue
    xvfb = subprocess.Popen(["Xvfb", f":{n}", "-screen", "0", f"{W}x{H}x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    end = time.monotonic() + 10
    while time.monotonic() < end and xvfb.poll() is None:
        if subprocess.run(["xdpyinfo", "-display", f":{n}"], capture_output=True).returncode == 0:
            display = f":{n}"
            break
        time.sleep(0.2)
    if display:
        break
    xvfb.kill()
    xvfb.wait()
if not display:
    print("SKIP: no display can start: Xvfb did not come up on any display number tried")
    sys.exit(SKIP)

viewer = serve = None
failures = 0


def check(cond, message):
    global failures
    print(("ok: " if cond else "FAIL: ") + message)
    failures += 0 if cond else 1


try:
    empty = robot_in(shot(display, "before"))
    check(empty[0] == 0, f"no body-coloured pixel on the display before the viewer ({empty[0]})")
    env = dict(os.environ, DISPLAY=display, LIBGL_ALWAYS_SOFTWARE="1")
    # The MPC trot, long enough for a slow machine's screenshots (the viewer ends with the run):
    # trotting in place for the viewer alone (the robot stays where the camera looks), trotting
    # a circle for the attached viewer (the robot must move on screen, and stay on it).
    trot = (open(os.path.join(source, "scenarios", "mpc_trot.yaml")).read()
            .replace("robot: alphred2", f"robot: {source}/robots/alphred2").replace("duration_s: 20.0", "duration_s: 120.0"))
    scenario = os.path.join(scratch, "mpc_trot_in_place.yaml")
    with open(scenario, "w") as f:
        f.write(trot.replace("{t: 1.0, vx: 0.4}", "{t: 1.0, vx: 0.0}"))
    walking = os.path.join(scratch, "mpc_trot_circle.yaml")
    with open(walking, "w") as f:
        f.write(trot.replace("{t: 1.0, vx: 0.4}", "{t: 1.0, vx: 0.25, yaw_rate: 0.75}"))
    log = open(os.path.join(scratch, "viewer.txt"), "w")
    viewer = subprocess.Popen([alphred, "view", scenario], env=env, stdout=log, stderr=subprocess.STDOUT)
    found = (0, None, None)
    end = time.monotonic() + 90
    k = 0
    while time.monotonic() < end and viewer.poll() is None:
        time.sleep(1.0)
        found = robot_in(shot(display, f"viewer{k}"))
        k += 1
        if found[0] > 200:
            break
    check(viewer.poll() is None, "the viewer is running")
    n, centre, box = found
    check(n > 200, f"the robot's colour on screen: {n} sampled pixels (every 2nd pixel, 2nd row)")
    if centre:
        cx, cy = centre
        check(0.25 * W < cx < 0.75 * W and 0.2 * H < cy < 0.8 * H,
              f"near the middle of the window, where the camera looks at the body: centroid ({cx:.0f}, {cy:.0f}) px "
              f"of {W}x{H}, box {box}")
    viewer.send_signal(signal.SIGTERM)
    viewer.wait(timeout=10)

    # Attached to a running serve: the viewer steps nothing, it shows the served robot.
    name = f"viewtest{os.getpid()}"
    serve = subprocess.Popen([alphred, "serve", walking, "--realtime", "--view", name, "--duration", "60",
                              "--out", os.path.join(scratch, "serve")], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True)
    log_path = os.path.join(scratch, "attached.txt")
    viewer = subprocess.Popen([alphred, "view", walking, "--attach", name, "--fixed-camera"], env=env,
                              stdout=open(log_path, "w"), stderr=subprocess.STDOUT)

    def served():
        """(t, base x, base y) of each frame the attached viewer reported drawing."""
        out = []
        for line in open(log_path):
            if line.startswith("attached to"):
                t = float(line.split("t = ")[1].split(" s")[0])
                x = float(line.split("base x ")[1].split(" m")[0])
                y = float(line.split(", y ")[1].split(" m")[0])
                out.append((t, x, y))
        return out

    def served_times():
        return [f[0] for f in served()]

    end = time.monotonic() + 60
    while time.monotonic() < end and viewer.poll() is None and (not served_times() or served_times()[-1] < 1.5):
        time.sleep(0.2)
    def robot_on_screen(name):
        # The window may not have drawn the attached robot yet when the log says attached (a CI
        # run saw 0 robot pixels there): screenshots until the robot shows, for up to 15 s.
        end = time.monotonic() + 15
        for i in itertools.count():
            found = robot_in(shot(display, f"{name}{i}"))
            if found[0] > 100 or time.monotonic() > end or viewer.poll() is not None:
                return found
            time.sleep(0.3)

    def served_after(t_s):
        # The served clock, not the wall's: on a loaded machine the viewer's frames lag.
        end = time.monotonic() + 15
        while time.monotonic() < end and viewer.poll() is None and (served_times() or [-1])[-1] < t_s:
            time.sleep(0.1)
        return (served_times() or [-1])[-1]

    a = robot_on_screen("attached_a")
    t_a = served_times()[-1] if served_times() else -1
    # A second shot 1 s of served time later (0.25 m along the circle, tens of pixels); should
    # that shot catch the robot back near where it was (a lag near the circle's 8.4 s period),
    # one more each served second after, up to four.
    b, t_b, moved = (0, None, None), -1, 0
    for i in range(4):
        t_b = served_after(t_a + 1.0 * (i + 1))
        b = robot_on_screen(f"attached_b{i}_")
        moved = ((a[1][0] - b[1][0]) ** 2 + (a[1][1] - b[1][1]) ** 2) ** 0.5 if a[1] and b[1] else 0
        if moved > 20 or viewer.poll() is not None:
            break
    check(viewer.poll() is None and t_a >= 1.5 and t_b >= t_a + 1.0,
          f"attached: the viewer shows the served run's time advancing ({t_a:.2f} s, then {t_b:.2f} s)")
    check(a[0] > 100 and b[0] > 100 and moved > 20,
          f"attached: the robot on screen ({a[0]} and {b[0]} pixels) moved {moved:.0f} px as the served robot trotted")
    viewer.send_signal(signal.SIGTERM)
    viewer.wait(timeout=10)

    # The default camera follows the body: shots while the served robot is on the circle's far
    # side (0.4-0.66 m from its start, 150-250 px off the fixed camera's centre) find it where
    # the in-place robot was, within 60 px.
    viewer = subprocess.Popen([alphred, "view", walking, "--attach", name], env=env, stdout=open(log_path, "w"),
                              stderr=subprocess.STDOUT)
    followed = []
    end = time.monotonic() + 40
    while time.monotonic() < end and viewer.poll() is None and len(followed) < 2:
        frames = served()
        if frames and frames[-1][0] > (followed[-1][0] + 1.0 if followed else 0.0) and \
                (frames[-1][1] ** 2 + frames[-1][2] ** 2) ** 0.5 > 0.4:
            f = robot_on_screen(f"follow{len(followed)}_")
            after = served()[-1]
            if (after[1] ** 2 + after[2] ** 2) ** 0.5 > 0.4:   # still far out when the shot was taken
                followed.append((after[0], (after[1] ** 2 + after[2] ** 2) ** 0.5, f))
        time.sleep(0.1)
    offsets = [((f[1][0] - centre[0]) ** 2 + (f[1][1] - centre[1]) ** 2) ** 0.5 if f[1] and centre else 1e9
               for _, _, f in followed]
    check(len(followed) == 2 and max(offsets) < 60,
          "attached, following: the robot " + ", ".join(f"{d:.2f} m from its start at t = {t:.2f} s is {o:.0f} px"
                                                        for (t, d, _), o in zip(followed, offsets))
          + " from where the in-place robot was on screen")
finally:
    if serve and serve.poll() is None:
        serve.send_signal(signal.SIGINT)
        try:
            serve.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            serve.kill()
    if viewer and viewer.poll() is None:
        viewer.send_signal(signal.SIGTERM)
        try:
            viewer.wait(timeout=10)
        except subprocess.TimeoutExpired:
            viewer.kill()
    if xvfb and xvfb.poll() is None:
        xvfb.terminate()
        xvfb.wait(timeout=10)
print(f"{max(0, 7 - failures)} passed, {failures} failed")
sys.exit(1 if failures else 0)
