#!/usr/bin/env python3
"""Each leg's least clearance from a box over a run, on MuJoCo's truth (docs/modes.md,
"The entry keeps its legs clear of the terrain it knows").

    /usr/bin/python3 scripts/tripod_leg_clearance.py RUN_DIR XMIN,YMIN,ZMIN XMAX,YMAX,ZMAX [T0 T1]

Reads RUN_DIR/log.csv: the true base pose (base_*_m, roll/pitch/yaw_rad) and joint angles
(q_limbN_*), puts each leg's hip-yaw axis, hip pitch, knee and foot centre through ALPHRED-2's
forward kinematics (src/model/leg_kinematics.h: hips 0.20 m out at 45, 135, 225, 315 deg,
l0 0.065, l1 0.30, l2 0.30 m) and prints, per limb, the least distance over [T0, T1] of its
femur (capsule radius 0.025), tibia (0.015) and foot sphere (0.02) from the box (negative: in
it), with the time. The distances are sampled (201 points a link), to the millimetre.
"""
import csv
import math
import sys

L0, L1, L2 = 0.065, 0.30, 0.30
HIP_R, ANGLES = 0.20, (45.0, 135.0, 225.0, 315.0)


def rot(r, p, y):
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def main():
    if len(sys.argv) not in (4, 6):
        print(__doc__)
        return 2
    lo = [float(v) for v in sys.argv[2].split(",")]
    hi = [float(v) for v in sys.argv[3].split(",")]
    t0, t1 = (float(sys.argv[4]), float(sys.argv[5])) if len(sys.argv) == 6 else (-1e9, 1e9)

    def point_box(p):
        return math.sqrt(sum(max(lo[i] - p[i], 0.0, p[i] - hi[i]) ** 2 for i in range(3)))

    def seg_box(a, b):
        return min(point_box([a[i] + (b[i] - a[i]) * k / 200.0 for i in range(3)]) for k in range(201))

    best = {}
    with open(sys.argv[1] + "/log.csv") as f:
        for row in csv.DictReader(f):
            t = float(row["t_s"])
            if t < t0 or t > t1:
                continue
            R = rot(float(row["roll_rad"]), float(row["pitch_rad"]), float(row["yaw_rad"]))
            o = [float(row["base_x_m"]), float(row["base_y_m"]), float(row["base_z_m"])]
            for limb in range(4):
                a = math.radians(ANGLES[limb])
                q1, q2, q3 = (float(row["q_limb%d_%s" % (limb + 1, j)]) for j in ("hip_yaw", "hip_pitch", "knee"))

                def world(rho, z):
                    lx, ly = rho * math.cos(q1), rho * math.sin(q1)
                    b = (HIP_R * math.cos(a) + math.cos(a) * lx - math.sin(a) * ly,
                         HIP_R * math.sin(a) + math.sin(a) * lx + math.cos(a) * ly, z)
                    return [o[i] + sum(R[i][k] * b[k] for k in range(3)) for i in range(3)]

                pitch = world(L0, 0.0)
                knee = world(L0 + L1 * math.cos(q2), -L1 * math.sin(q2))
                foot = world(L0 + L1 * math.cos(q2) + L2 * math.cos(q2 + q3), -(L1 * math.sin(q2) + L2 * math.sin(q2 + q3)))
                d = min(seg_box(pitch, knee) - 0.025, seg_box(knee, foot) - 0.015, point_box(foot) - 0.02)
                if limb not in best or d < best[limb][0]:
                    best[limb] = (d, t)
    for limb in sorted(best):
        print("limb %d: least clearance %.3f m at %.3f s" % (limb + 1, best[limb][0], best[limb][1]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
