#!/usr/bin/env python3
"""D Table 5.1 through the belly pick-up (issue 13): the nine boxes, empty, one scenario each.

    python3 scripts/manip_table_5_1.py write [--check] [--robot NAME]   # scenarios/table_5_1[_NAME]/boxN.yaml, every robot of TURNED
    python3 scripts/manip_table_5_1.py run BINARY OUT [--robot NAME] [--boxes 1,2,..]   # BINARY run each into OUT/boxN
    python3 scripts/manip_table_5_1.py table OUT [--robot NAME]        # the markdown table of docs/manipulation.md

Nine scenario files rather than a sweep: the box's size, its place and its mass all follow from
the box (the place from its extent along the heading, the mass from its board area), and a sweep
varies a product of independent keys. The sizes come from src/task/table_5_1.h (the one copy of
D's table); `write --check` (exit 1 when a file differs) keeps the files in step with it.

Each scenario is scenarios/pick_box4.yaml with the box changed (omni, lie on the belly at 0.5 s,
the pick at 4.5 s, on the EKF):
- size: the package's y faces are the sprung ones (sim/package.h), so the faces the pads clamp are
  given as y: a box the geometry check takes turned 90 deg (TURNED: on alphred2 box 4) as width x
  length (pick_box4's orientation), every other box as D prints it, length along the faced limb's
  heading.
- mass: empty cardboard, single-wall corrugated board of 0.5 kg/m^2 over the box's surface, but
  not under 0.09 kg: the package's face model (2000 N/m on a plate of a tenth of the mass) is
  stable under the 1 ms integrator only from 0.08 kg (runtime/scenario_packages.h refuses lighter).
- place: every box with its near face where box 4's is in pick_box4 (0.5475 m out on the heading
  as the body sits; box 4 at pick_box4's pose): clear of the faced limb's foot standing (0.46 m
  out at its far edge) and parked on the belly (0.535 m), where MuJoCo would otherwise start with
  the box inside the leg, and as near as that allows to the pads; a box taller than 18 cm (box 3)
  0.65 m out, clear of the standing leg's knee and tibia.
"""
import json
import math
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BOARD_KG_PER_M2 = 0.5
MASS_FLOOR_KG = 0.09
FRICTION = 0.6
YAW_DEG = 44.7                      # pick_box4's: the box's x along the heading as the body sits
BOX4_POS_W = (0.4452, 0.4604)       # pick_box4's centre; 0.655 m out in the body's K after the sit
BOX4_D_K = 0.655
NEAR_FACE_K = BOX4_D_K - 0.5 * 0.215   # box 4's near face in pick_box4: 0.5475 m out
# A box taller than this starts inside the standing faced leg at NEAR_FACE_K (box 3, 27 cm: its
# knee and tibia, the box pushed 7.1 cm at the start): its near face goes to NEAR_FACE_TALL_K.
TALL_M, NEAR_FACE_TALL_K = 0.18, 0.65
# Per robot, the boxes the geometry check takes turned 90 deg (the pads on its ends), given
# width x length here so that the clamped faces are the package's sprung y faces: alphred2's from
# docs/manipulation.md "Which boxes the geometry can grasp", the variant's from task_test
# GraspTable51.TheInwardPadsVariantGraspsWhereItsMujocoPadsStand.
TURNED = {"alphred2": {4}, "alphred2_inward_pads": {4}}


def table_5_1():
    text = open(os.path.join(ROOT, "src", "task", "table_5_1.h")).read()
    rows = re.findall(r"\{(\d+), ([0-9.]+), ([0-9.]+), ([0-9.]+)\}", text)
    boxes = [(int(n), float(l), float(w), float(h)) for n, l, w, h in rows]
    if [b[0] for b in boxes] != list(range(1, 10)):
        sys.exit("src/task/table_5_1.h: expected boxes 1-9, read %s" % [b[0] for b in boxes])
    return boxes


def mass_kg(l, w, h):
    return max(MASS_FLOOR_KG, BOARD_KG_PER_M2 * 2.0 * (l * w + l * h + w * h))


def folder(robot):
    return os.path.join(ROOT, "scenarios", "table_5_1" if robot == "alphred2" else "table_5_1_" + robot)


def scenario_text(n, l, w, h, robot):
    turned = n in TURNED[robot]
    size = (w, l, h) if turned else (l, w, h)
    ux, uy = BOX4_POS_W[0], BOX4_POS_W[1]
    r4 = math.hypot(ux, uy)
    near = NEAR_FACE_TALL_K if h > TALL_M else NEAR_FACE_K
    d_k = near + 0.5 * size[0]
    r = r4 + d_k - BOX4_D_K
    x, y = ux / r4 * r, uy / r4 * r
    m = mass_kg(l, w, h)
    place = ("with its near face %.4f m out on the heading as the body sits, as box 4's in pick_box4" % NEAR_FACE_K
             if h <= TALL_M else "with its near face %.2f m out on the heading: nearer, the standing faced leg is inside it"
             % NEAR_FACE_TALL_K)
    board = BOARD_KG_PER_M2 * 2.0 * (l * w + l * h + w * h)
    why_mass = ("%.1f kg/m^2 cardboard over its surface" % BOARD_KG_PER_M2 if m > MASS_FLOOR_KG
                else "the face model's floor; %.1f kg/m^2 cardboard would be %.3f kg" % (BOARD_KG_PER_M2, board))
    lines = [
        "# Written by scripts/manip_table_5_1.py write (edit the script, not this file).",
        "# D Table 5.1 box %d, %g x %g x %g cm, empty: %.3f kg (%s)." % (n, 100 * l, 100 * w, 100 * h, m, why_mass),
        "# %s." % ("Given width x length: its ends are the clamped (sprung y) faces" if turned
                   else "Length along the faced limb's heading"),
        "# Placed %s." % place,
        "# The belly pick-up of scenarios/pick_box4.yaml.",
        "name: table_5_1_box%d" % n,
        "robot: %s" % robot,
        "duration_s: 60.0",
        "seed: 1",
        "mode: omni",
        "gait: {name: stand, stance_s: 0.25, swing_s: 0.25}",
        "controller: mpc",
        "estimator: ekf",
        "packages:",
        "  - {name: box%d, size: [%.3f, %.3f, %.3f], mass_kg: %.3f, pos: [%.4f, %.4f, %.4f], yaw_deg: %g, friction: %g}" % (
            n, size[0], size[1], size[2], m, x, y, 0.5 * h, YAW_DEG, FRICTION),
        "commands:",
        "  - {t: 0.0, vx: 0.0}",
        "  - {t: 0.5, mode: caster}",
        "tasks:",
        "  - {t: 4.5, type: pick, package: box%d}" % n,
    ]
    return "\n".join(lines) + "\n"


def option(args, name, default):
    if name in args:
        i = args.index(name)
        if i + 1 >= len(args):
            sys.exit("%s needs a value" % name)
        value = args[i + 1]
        del args[i:i + 2]
        return value
    return default


def write(args):
    check = "--check" in args
    robot = option(args, "--robot", None)
    stale = []
    for r in [robot] if robot else sorted(TURNED):
        out = folder(r)
        for n, l, w, h in table_5_1():
            path = os.path.join(out, "box%d.yaml" % n)
            text = scenario_text(n, l, w, h, r)
            old = open(path).read() if os.path.exists(path) else None
            if old != text:
                stale.append(path)
                if not check:
                    os.makedirs(out, exist_ok=True)
                    with open(path, "w") as fh:
                        fh.write(text)
    if check and stale:
        print("out of date (run python3 scripts/manip_table_5_1.py write): " + ", ".join(stale))
        return 1
    return 0


def run(args):
    robot = option(args, "--robot", "alphred2")
    boxes = option(args, "--boxes", "1,2,3,4,5,6,7,8,9")
    if len(args) != 2:
        sys.exit(__doc__)
    binary, out = args
    for n in (int(b) for b in boxes.split(",")):
        dest = os.path.join(out, "box%d" % n)
        if os.path.exists(os.path.join(dest, "summary.json")):
            continue   # resumable
        scenario = os.path.join(folder(robot), "box%d.yaml" % n)
        print("box %d: %s" % (n, scenario), flush=True)
        subprocess.run(["nice", "-n", "10", binary, "run", scenario, "--out", dest], check=True,
                       stdout=subprocess.DEVNULL)
    return 0


def cm(v):
    return "%.1f" % (100 * v)


def table(args):
    robot = option(args, "--robot", "alphred2")
    if len(args) != 1:
        sys.exit(__doc__)
    out = args[0]
    rows = ["| box | size (cm) | mass (kg) | pick | why | scanned L x W x H (cm) | mass estimate (kg, least squares / hip pitch) "
            "| clamp force by D (5.1) (N per pad) | grip (N per pad) | slip margin 2 mu F / m g | on the back | box moved (cm) | fall |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for n, l, w, h in table_5_1():
        path = os.path.join(out, "box%d" % n, "summary.json")
        if not os.path.exists(path):
            rows.append("| %d | %s x %s x %s | - | not run | | | | | | | | | |" % (n, cm(l), cm(w), cm(h)))
            continue
        s = json.load(open(path))
        picks = [t for t in s.get("tasks", []) if t.get("type") == "pick"]
        if not picks:
            sys.exit("%s: no pick task" % path)
        t = picks[0]
        e, truth, g = t.get("estimate") or {}, t.get("truth") or {}, t.get("grasp") or {}
        m = truth.get("mass_kg", float("nan"))
        status = t["status"]
        if status == "ok":
            pick = "lifted, latched"
        elif status == "refused":
            pick = "refused (%s%s)" % (g.get("verdict", "?"), ", turned" if g.get("turned_90_deg") else "")
        else:
            pick = "failed"
        why = t.get("reason", "").replace("refused before contact: ", "")
        if g.get("verdict") == "blocked_by_faced_limb":
            # The pads reach the faces' centres only with the box's near end on the parked foot.
            extent = truth["size_m"][1 if g.get("turned_90_deg") else 0]
            why = "its near end would stand on the faced limb's parked foot: near face at most %.3f m out, the foot to %.3f m" % (
                g["front_window_m"][1] - 0.5 * extent, g["faced_foot_far_edge_m"])
        if "size_m" in e:
            # Both in the package's own axes (summary.json's order: x, y, z as the scenario gives them).
            est, tru = e["size_m"], truth["size_m"]
            src = e.get("size_source", ["measured"] * 3)
            scanned = " x ".join("%s%s (%s)" % (cm(a), " deduced" if how == "deduced" else "", cm(b))
                                 for a, b, how in zip(est, tru, src))
        else:
            scanned = "-"
        if "mass_kg_least_squares" in e:
            mass = "%.3f / %.3f (%.3f)" % (e["mass_kg_least_squares"], e["mass_kg_hip_pitch"], m)
        else:
            mass = "-"
        clamp = " / ".join("%.1f" % f for f in e["clamp_force_n"]) if "clamp_force_n" in e and e.get(
            "clamp_torque_cap_nm", 0) > 0 else "-"
        grip = e.get("grip_force_n")
        grip_s = "%.1f" % grip if grip else "-"
        slip = "%.2f" % (2 * FRICTION * grip / (m * 9.81)) if grip else "-"
        back = [p for p in s.get("packages", []) if p.get("name") == t.get("package")]
        text = open(os.path.join(folder(robot), "box%d.yaml" % n)).read()
        p0 = [float(v) for v in re.search(r"pos: \[([^\]]*)\]", text).group(1).split(",")]
        moved = "%.1f" % (100 * math.dist(p0, back[0]["pos_m"])) if back else "-"
        on_back = ("yes" if back[0]["on_back"] else "no") + (", upright" if back[0]["upright"] else ", not upright") \
            if back else "-"
        rows.append("| %d | %s x %s x %s | %.3f | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            n, cm(l), cm(w), cm(h), m, pick, why, scanned, mass, clamp, grip_s, slip, on_back, moved,
            "yes" if s.get("fell") else "no"))
    print("\n".join(rows))
    return 0


def main():
    args = sys.argv[1:]
    if not args or args[0] not in ("write", "run", "table"):
        sys.exit(__doc__)
    return {"write": write, "run": run, "table": table}[args[0]](args[1:])


if __name__ == "__main__":
    sys.exit(main())
