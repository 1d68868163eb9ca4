#!/usr/bin/env python3
"""Writes robots/<variant>/<variant>.xml (MJCF) and robots/<variant>/robot.yaml from the one
parameter set below, so the simulator's model and the controller's parameters cannot drift.

    python3 robots/generate.py          # rewrite both variants
    python3 robots/generate.py --check  # exit 1 if the committed files differ (run by ctest)

Standard library only. Numbers from D (reference/dissertation.txt) are marked "D"; the rest
are representative of ALPHRED-2 and chosen here (D gives no link lengths or actuator limits).
The body's inertia is solved for so that the whole robot in the dynamic-mode nominal pose has
the inertia of D (4.63) about its centre of mass.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# ---------------------------------------------------------------- parameters (SI units)
TOTAL_MASS = 17.55                       # D Table 4.1
NOMINAL_INERTIA = (0.85, 1.30, 1.13)     # D (4.63), whole robot, dynamic-mode pose, about CoM
HIP_RADIUS = 0.20                        # hip-yaw axes on a circle in the body's z = 0 plane
LIMB_ANGLES_DEG = (45.0, 135.0, 225.0, 315.0)  # radially symmetric, limb 1..4
# The corner each limb serves in the default heading (x forward, y left): the dynamic mode's
# front-left etc. Gaits pair limbs by these roles (trot: the diagonals).
LIMB_ROLES = ("front_left", "hind_left", "hind_right", "front_right")
# The biped stance stands on one diagonal (D 5.1, MODE_STANCE["biped"]); the other carries
# packages (D 5).
BIPED_STANCE_PAIR = ("front_left", "hind_right")
MANIPULATION_PAIR = ("hind_left", "front_right")
L0, L1, L2 = 0.065, 0.30, 0.30           # yaw->pitch offset, femur, tibia (hip pitch->knee->foot)
FOOT_RADIUS = 0.02                       # rubber half-sphere foot, D 4.3.5
YAW_LINK_MASS, YAW_LINK_COM = 1.00, 0.035      # carries the hip-pitch and knee BEAR modules
YAW_LINK_INERTIA = (0.0015, 0.0022, 0.0022)
FEMUR_MASS, FEMUR_COM = 0.40, 0.12
FEMUR_INERTIA = (0.0003, 0.0036, 0.0036)
TIBIA_MASS, TIBIA_COM = 0.495, 0.19      # D 4.3.6.3: 0.495 kg (foot included)
TIBIA_INERTIA = (0.0002, 0.0032, 0.0032)
HEAVY_TIBIA_MASS = 2.02                  # D 4.3.6.3 heavy-feet variant, inertia scaled with mass
# Wings: two per foot on the feet of BIPED_STANCE_PAIR only (D 5.1; the manipulation pair
# carries tools instead, D 5). Each is a capsule of the foot's radius on the foot's extra
# degree of freedom, a hinge at the foot centre about the tibia's z axis: stowed (w = 0) it
# lies along the tibia above the foot, which stays today's point foot; deployed (w = pi/2)
# the pair lies along the hip-pitch axis, so the foot becomes a bar of BAR_LENGTH end to end
# (D 5.1: "the foot acts like a 24.5 cm bar") across the line between the biped feet. With
# the capsule's radius equal to the foot's and its axis through the foot centre, the bar's
# lower edge is the sole's height at any rotation about the bar (any body height, any tibia
# tilt in the leg's plane): flush in the biped pose and wherever the height is adjusted.
BAR_LENGTH = 0.245                       # D 5.1, end to end, rounded ends included
WING_MASS = 0.025                        # aluminium wing, each
WING_REACH = BAR_LENGTH / 2              # foot centre to a wing's tip
# The capsule starts this far from the foot centre: stowed, the wing then lies along the
# tibia above the IR sensor's ray (IR_SETBACK above the foot centre, looking along the tibia)
# and clear of the ground; deployed, the foot sphere fills the bar's middle, and only the
# bar's ends matter for its line contact on the ground.
WING_INNER = 0.072
WING_RANGE = (0.0, 1.5708)               # 0 stowed along the tibia, pi/2 deployed across it
# Four passive ball casters under the belly (D 2.1), each a ball transfer unit: a ball on a
# ball joint in a housing on the body, so it rolls and swivels freely in every direction.
# D gives no caster numbers: chosen here. The ball is solid nylon (PA6, 1140 kg/m^3); its
# mass comes out of the body's, so the total stays D Table 4.1's.
CASTER_RADIUS, CASTER_RING = 0.025, 0.12  # m; centres on a ring, at 0, 90, 180, 270 deg
CASTER_COUNT, CASTER_PREFIX = 4, "caster"  # MJCF bodies and geoms caster1..caster4
CASTER_BALL_MASS = 1140.0 * 4.0 / 3.0 * math.pi * CASTER_RADIUS ** 3   # 0.0746 kg
# Rolling resistance F = c_rr N (a polymer ball on a hard floor: c_rr 0.01-0.02). MuJoCo's
# rolling friction (condim 6) resists the ball's rolling with a torque mu_roll N, which a
# non-slipping ball turns into a force mu_roll N / r at the floor: mu_roll = c_rr r.
CASTER_RRC = 0.015
CASTER_ROLLING_FRICTION = CASTER_RRC * CASTER_RADIUS   # m
WING_DEPLOYED = 1.5708
BODY_RADIUS, BODY_HALF_HEIGHT = 0.16, 0.06
JOINT_RANGE_DEG = {"hip_yaw": 92.0, "hip_pitch": 92.0, "knee": 170.0}  # D Table 2.1; knee: D Fig. 2.2
ARMATURE = 0.006                         # reflected rotor inertia at the output, 10:1 (D 2.2)
JOINT_DAMPING = 0.05                     # N m s / rad, bearing and belt losses
# BEAR module at its 10:1 output (D 2.2; D's Table 2.2 is not in the text): chosen values.
PEAK_TORQUE, CONT_TORQUE = 32.0, 11.0    # N m
FULL_TORQUE_SPEED, NO_LOAD_SPEED = 12.0, 28.0  # rad/s: full torque below, zero at no-load
# The wing servo holds the bar against the ground's push (a foot's whole load at a wing tip
# is ~86 N x 0.1 m): a high-ratio, stiff servo, its rotor reflected through the gear as armature.
WING_TORQUE, WING_KP = 12.0, 2000.0
WING_ARMATURE, WING_DAMPING = 0.005, 0.5
# IR range sensor on the tibia, this far above the foot centre, looking along the tibia
# through the foot (MuJoCo rangefinders ignore their own body).
IR_SETBACK = 0.05
CONTACT_THRESHOLD = 10.0                 # N, D 4.3.5
NOMINAL_HEIGHT = 0.40                    # body origin above flat ground, standing modes
PHYSICS_DT = 0.001
# Collision bits (MuJoCo: a and b touch when a.contype & b.conaffinity or b.contype &
# a.conaffinity): bit 1 the terrain's conaffinity, bit 2 the robot's own.
CONTYPE_ROBOT, CONAFFINITY_ROBOT = 1 | 2, 2
# The convex MPC's state weights L (Theta, p, omega, v) and force weight alpha, D Table 4.1.
MPC_WEIGHTS = {"theta": (1.0, 1.0, 1.0), "position": (3.0, 3.0, 50.0), "omega": (0.0, 0.0, 0.0),
               "velocity": (0.27, 0.27, 0.0), "force": 1e-6}

# Nominal foot-sphere centres in the body frame per mode of D 2.1, limb 1..4 (x, y, z).
def _radial(angle_deg, radius, z):
    a = math.radians(angle_deg)
    return (radius * math.cos(a), radius * math.sin(a), z)

FOOT_Z = -(NOMINAL_HEIGHT - FOOT_RADIUS)
CASTER_HEIGHT = BODY_HALF_HEIGHT + 0.01 + CASTER_RADIUS  # body origin height on the casters
MODES = {
    "omni": [_radial(a, 0.44, FOOT_Z) for a in LIMB_ANGLES_DEG],
    "dynamic": [(0.38, 0.20, FOOT_Z), (-0.38, 0.20, FOOT_Z),
                (-0.38, -0.20, FOOT_Z), (0.38, -0.20, FOOT_Z)],
    "tripod": [_radial(15.0, 0.40, FOOT_Z), _radial(135.0, 0.40, FOOT_Z),
               _radial(255.0, 0.40, FOOT_Z), _radial(315.0, 0.35, -0.15)],
    "biped": [_radial(45.0, 0.30, FOOT_Z), _radial(135.0, 0.40, -0.10),
              _radial(225.0, 0.30, FOOT_Z), _radial(315.0, 0.40, -0.10)],
    "caster": [_radial(a, 0.55, -(CASTER_HEIGHT - FOOT_RADIUS)) for a in LIMB_ANGLES_DEG],
}
MODE_HEIGHT = {"omni": NOMINAL_HEIGHT, "dynamic": NOMINAL_HEIGHT, "tripod": NOMINAL_HEIGHT,
               "biped": NOMINAL_HEIGHT, "caster": CASTER_HEIGHT}
MODE_STANCE = {"omni": [1, 1, 1, 1], "dynamic": [1, 1, 1, 1], "tripod": [1, 1, 1, 0],
               "biped": [1, 0, 1, 0], "caster": [1, 1, 1, 1]}


# ---------------------------------------------------------------- small 3x3 algebra
def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]

def mat_vec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]

def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]

def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]

def rot_y(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]

def add(a, b):
    return [a[i] + b[i] for i in range(3)]

def diag(d):
    return [[d[0], 0.0, 0.0], [0.0, d[1], 0.0], [0.0, 0.0, d[2]]]


def leg_ik(p_leg):
    """Knee-out branch (q3 >= 0), |q1| <= pi/2; same convention as src/model/leg_kinematics.h."""
    x, y, z = p_leg
    s = 1.0 if x >= 0 else -1.0
    q1 = math.atan2(s * y, s * x)
    rho = s * math.hypot(x, y)
    u, w = rho - L0, -z
    c3 = (u * u + w * w - L1 * L1 - L2 * L2) / (2 * L1 * L2)
    if abs(c3) > 1:
        raise ValueError("nominal foot position out of reach: %s" % (p_leg,))
    q3 = math.acos(c3)
    q2 = math.atan2(w, u) - math.atan2(L2 * math.sin(q3), L1 + L2 * math.cos(q3))
    return (q1, q2, q3)


def limb_frame(i):
    a = math.radians(LIMB_ANGLES_DEG[i])
    return [HIP_RADIUS * math.cos(a), HIP_RADIUS * math.sin(a), 0.0], rot_z(a)


def nominal_joints(mode):
    out = []
    for i, p in enumerate(MODES[mode]):
        hip, r = limb_frame(i)
        out.append(leg_ik(mat_vec(transpose(r), [p[k] - hip[k] for k in range(3)])))
    return out


def leg_bodies(i, q, tibia_mass):
    """(mass, com_B, R_B, inertia_diag) of each moving body of limb i at joints q."""
    hip, r_limb = limb_frame(i)
    tib_inertia = [v * tibia_mass / TIBIA_MASS for v in TIBIA_INERTIA]
    r_yaw = mat_mul(r_limb, rot_z(q[0]))
    r_fem = mat_mul(r_yaw, rot_y(q[1]))
    r_tib = mat_mul(r_fem, rot_y(q[2]))
    p_fem = add(hip, mat_vec(r_yaw, [L0, 0, 0]))
    p_tib = add(p_fem, mat_vec(r_fem, [L1, 0, 0]))
    p_foot = add(p_tib, mat_vec(r_tib, [L2, 0, 0]))
    wing_com = add(p_foot, mat_vec(r_tib, [wing_com_x(), 0, 0]))  # stowed along the tibia
    parts = [
        (YAW_LINK_MASS, add(hip, mat_vec(r_yaw, [YAW_LINK_COM, 0, 0])), r_yaw, YAW_LINK_INERTIA),
        (FEMUR_MASS, add(p_fem, mat_vec(r_fem, [FEMUR_COM, 0, 0])), r_fem, FEMUR_INERTIA),
        (tibia_mass, add(p_tib, mat_vec(r_tib, [TIBIA_COM, 0, 0])), r_tib, tib_inertia),
    ]
    if has_wings(i):
        parts += [(WING_MASS, wing_com, r_tib, wing_inertia()), (WING_MASS, wing_com, r_tib, wing_inertia())]
    return parts


def has_wings(i):
    return LIMB_ROLES[i] in BIPED_STANCE_PAIR


def wing_com_x():
    """A wing's centre of mass in its frame: the middle of its capsule, along -x."""
    return -(WING_INNER + WING_REACH - FOOT_RADIUS) / 2


def wing_inertia():
    """About the wing's CoM: a thin rod over the capsule (segment plus its two caps)."""
    rod = WING_MASS * (WING_REACH - WING_INNER + FOOT_RADIUS) ** 2 / 12
    return (1e-6, rod, rod)


def wing_contact_half_span():
    """Half the distance between the bar's two extreme ground contacts (the capsule ends)."""
    return WING_REACH - FOOT_RADIUS


def limb_mass(i, tibia_mass):
    return YAW_LINK_MASS + FEMUR_MASS + tibia_mass + (2 * WING_MASS if has_wings(i) else 0.0)


def body_mass():
    return TOTAL_MASS - sum(limb_mass(i, TIBIA_MASS) for i in range(4)) - CASTER_COUNT * CASTER_BALL_MASS


def caster_pos(k):
    """Centre of caster ball k (0-based) in the body frame."""
    a = math.radians(360.0 / CASTER_COUNT * k)
    return [CASTER_RING * math.cos(a), CASTER_RING * math.sin(a), -(BODY_HALF_HEIGHT + 0.01)]


def caster_bodies():
    """(mass, com_B, R_B, inertia_diag) of each caster ball: a solid sphere."""
    i = 0.4 * CASTER_BALL_MASS * CASTER_RADIUS ** 2
    return [(CASTER_BALL_MASS, caster_pos(k), diag([1, 1, 1]), (i, i, i)) for k in range(CASTER_COUNT)]


def fit_body_inertia():
    """Body inertia about its origin (its CoM) so the whole robot matches D (4.63): a full
    matrix, since wings on one diagonal pair only (BIPED_STANCE_PAIR) give the legs a product
    of inertia I_xy that the body cancels. Returned as (Ixx, Iyy, Izz, Ixy, Ixz, Iyz)."""
    q = nominal_joints("dynamic")
    parts = [(body_mass(), [0.0, 0.0, 0.0], diag([1, 1, 1]), (0.0, 0.0, 0.0))] + caster_bodies()
    for i in range(4):
        parts += leg_bodies(i, q[i], TIBIA_MASS)
    m = sum(p[0] for p in parts)
    com = [sum(p[0] * p[1][k] for p in parts) / m for k in range(3)]
    legs = [[0.0] * 3 for _ in range(3)]
    for mass, c, r, d in parts:
        rot = mat_mul(mat_mul(r, diag(d)), transpose(r))
        rel = [c[k] - com[k] for k in range(3)]
        rr = sum(v * v for v in rel)
        for a in range(3):
            for b in range(3):
                legs[a][b] += rot[a][b] + mass * ((rr if a == b else 0.0) - rel[a] * rel[b])
    body = [[(NOMINAL_INERTIA[a] if a == b else 0.0) - legs[a][b] for b in range(3)] for a in range(3)]
    for k in range(3):
        others = body[(k + 1) % 3][(k + 1) % 3] + body[(k + 2) % 3][(k + 2) % 3]
        if body[k][k] <= 0 or body[k][k] > others:
            raise ValueError("no physical body inertia fits D (4.63): %s" % body)
    det = (body[0][0] * (body[1][1] * body[2][2] - body[1][2] ** 2) - body[0][1] * (body[0][1] * body[2][2] - body[1][2] * body[0][2])
           + body[0][2] * (body[0][1] * body[1][2] - body[1][1] * body[0][2]))
    if det <= 0 or body[0][0] * body[1][1] - body[0][1] ** 2 <= 0:
        raise ValueError("body inertia not positive definite: %s" % body)
    return (body[0][0], body[1][1], body[2][2], body[0][1], body[0][2], body[1][2])


# ---------------------------------------------------------------- writers
def f(v):
    # 12 decimals: the MJCF and robot.yaml must agree far below the 1e-9 m the kinematics
    # tests ask for (6 decimals put the limb quaternions 1e-6 rad off the yaml's angles).
    if abs(v) < 1e-12:
        return "0"
    return ("%.12f" % v).rstrip("0").rstrip(".")

def vec(v):
    return " ".join(f(x) for x in v)


def mjcf(name, tibia_mass, body_inertia):
    tib_inertia = [v * tibia_mass / TIBIA_MASS for v in TIBIA_INERTIA]
    jr = {k: math.radians(v) for k, v in JOINT_RANGE_DEG.items()}
    lines = [
        '<!-- Generated by robots/generate.py: edit that file, not this one. -->',
        '<mujoco model="%s">' % name,
        '  <compiler autolimits="true" angle="radian"/>',
        '  <option timestep="%s" integrator="Euler"/>' % f(PHYSICS_DT),
        '  <default>',
        '    <joint damping="%s" armature="%s"/>' % (f(JOINT_DAMPING), f(ARMATURE)),
        '    <!-- Robot geoms touch the terrain (bit 1: terrain is contype 0, conaffinity 1; terrain,',
        '         priority 1, sets the friction) and each other (bit 2), so that physics says whether a',
        '         transition is clear: limbs and body, neighbouring hips and thighs. MuJoCo filters',
        '         each body against its parent (the body against the yaw links, a yaw link against',
        '         its femur, a femur against its tibia, a tibia against its wings). -->',
        '    <geom contype="%d" conaffinity="%d" condim="3" friction="0.1 0.005 0.0001" rgba="0.25 0.3 0.35 1"/>' % (CONTYPE_ROBOT, CONAFFINITY_ROBOT),
        '    <site group="3"/>',
        '    <default class="wing"><joint damping="%s" armature="%s" range="%s %s"/></default>' % (f(WING_DAMPING), f(WING_ARMATURE), f(WING_RANGE[0]), f(WING_RANGE[1])),
        '  </default>',
        '  <worldbody>',
        '    <body name="body" pos="0 0 %s">' % f(NOMINAL_HEIGHT),
        '      <freejoint name="root"/>',
        '      <inertial pos="0 0 0" mass="%s" fullinertia="%s"/>' % (f(body_mass()), vec(body_inertia)),
        '      <geom name="body" type="cylinder" size="%s %s" rgba="0.85 0.55 0.15 1"/>' % (f(BODY_RADIUS), f(BODY_HALF_HEIGHT)),
        '      <site name="imu" pos="0 0 0"/>',
    ]
    # Ball casters: the terrain's priority, so the contact takes the larger of each friction
    # coefficient: the floor's sliding grip (the ball's own is 0) and the ball's rolling
    # resistance, condim 6 (the larger condim) to have it. No joint damping or armature: the
    # rolling friction is the whole resistance (a ball transfer unit's bearing balls roll too).
    ball_inertia = 0.4 * CASTER_BALL_MASS * CASTER_RADIUS ** 2
    for k in range(CASTER_COUNT):
        n = "%s%d" % (CASTER_PREFIX, k + 1)
        lines += [
            '      <body name="%s" pos="%s">' % (n, vec(caster_pos(k))),
            '        <joint name="%s_ball" type="ball" damping="0" armature="0"/>' % n,
            '        <inertial pos="0 0 0" mass="%s" diaginertia="%s"/>' % (f(CASTER_BALL_MASS), vec([ball_inertia] * 3)),
            '        <geom name="%s" type="sphere" size="%s" priority="1" condim="6" friction="0 0 %s" rgba="0.1 0.1 0.1 1"/>'
            % (n, f(CASTER_RADIUS), f(CASTER_ROLLING_FRICTION)),
            '      </body>',
        ]
    for i in range(4):
        n = "limb%d" % (i + 1)
        hip, _ = limb_frame(i)
        a = math.radians(LIMB_ANGLES_DEG[i])
        quat = [math.cos(a / 2), 0, 0, math.sin(a / 2)]
        lines += [
            '      <body name="%s_yaw_link" pos="%s" quat="%s">' % (n, vec(hip), vec(quat)),
            '        <joint name="%s_hip_yaw" type="hinge" axis="0 0 1" range="%s %s"/>' % (n, f(-jr["hip_yaw"]), f(jr["hip_yaw"])),
            '        <inertial pos="%s 0 0" mass="%s" diaginertia="%s"/>' % (f(YAW_LINK_COM), f(YAW_LINK_MASS), vec(YAW_LINK_INERTIA)),
            '        <geom name="%s_yaw_link" type="capsule" fromto="0 0 0 %s 0 0" size="0.045"/>' % (n, f(L0)),
            '        <body name="%s_femur" pos="%s 0 0">' % (n, f(L0)),
            '          <joint name="%s_hip_pitch" type="hinge" axis="0 1 0" range="%s %s"/>' % (n, f(-jr["hip_pitch"]), f(jr["hip_pitch"])),
            '          <inertial pos="%s 0 0" mass="%s" diaginertia="%s"/>' % (f(FEMUR_COM), f(FEMUR_MASS), vec(FEMUR_INERTIA)),
            '          <geom name="%s_femur" type="capsule" fromto="0 0 0 %s 0 0" size="0.025"/>' % (n, f(L1)),
            '          <body name="%s_tibia" pos="%s 0 0">' % (n, f(L1)),
            '            <joint name="%s_knee" type="hinge" axis="0 1 0" range="%s %s"/>' % (n, f(-jr["knee"]), f(jr["knee"])),
            '            <inertial pos="%s 0 0" mass="%s" diaginertia="%s"/>' % (f(TIBIA_COM), f(tibia_mass), vec(tib_inertia)),
            '            <geom name="%s_tibia" type="capsule" fromto="0.03 0 0 %s 0 0" size="0.015"/>' % (n, f(L2 - FOOT_RADIUS)),
            '            <geom name="%s_foot" type="sphere" pos="%s 0 0" size="%s" rgba="0.1 0.1 0.1 1"/>' % (n, f(L2), f(FOOT_RADIUS)),
            '            <site name="%s_foot" pos="%s 0 0" type="sphere" size="%s"/>' % (n, f(L2), f(FOOT_RADIUS * 1.1)),
            '            <site name="%s_ir" pos="%s 0 0" zaxis="1 0 0"/>' % (n, f(L2 - IR_SETBACK)),
        ]
        for wing, sign in (("a", 1), ("b", -1)):
            if not has_wings(i):
                break
            seg = "%s 0 0 %s 0 0" % (f(-WING_INNER), f(-wing_contact_half_span()))
            lines += [
                '            <body name="%s_wing_%s" pos="%s 0 0">' % (n, wing, f(L2)),
                '              <joint name="%s_wing_%s" class="wing" type="hinge" axis="0 0 %d"/>' % (n, wing, sign),
                '              <inertial pos="%s 0 0" mass="%s" diaginertia="%s"/>' % (f(wing_com_x()), f(WING_MASS), vec(wing_inertia())),
                '              <geom name="%s_wing_%s" type="capsule" fromto="%s" size="%s" rgba="0.6 0.6 0.65 1"/>' % (n, wing, seg, f(FOOT_RADIUS)),
                '              <site name="%s_wing_%s" type="capsule" fromto="%s" size="%s"/>' % (n, wing, seg, f(FOOT_RADIUS * 1.1)),
                '            </body>',
            ]
        lines += ['          </body>', '        </body>', '      </body>']
    lines += ['    </body>', '  </worldbody>', '  <contact>',
              '    <!-- A foot\'s two wings hinge side by side on it: they are not parts a transition',
              '         brings together, and a touchdown\'s rattle would make them chatter. -->']
    for i in range(4):
        if not has_wings(i):
            continue
        n = "limb%d" % (i + 1)
        lines.append('    <exclude body1="%s_wing_a" body2="%s_wing_b"/>' % (n, n))
    lines += ['  </contact>', '  <tendon>']
    for i in range(4):
        n = "limb%d" % (i + 1)
        lines.append('    <!-- Parallel knee: its BEAR module on the yaw link turns the tibia\'s absolute'
                     ' pitch q_hip_pitch + q_knee through a belt (D 2). -->' if i == 0 else '')
        lines.append('    <fixed name="%s_knee_belt"><joint joint="%s_hip_pitch" coef="1"/><joint joint="%s_knee" coef="1"/></fixed>' % (n, n, n))
    lines += ['  </tendon>', '  <actuator>']
    for i in range(4):
        n = "limb%d" % (i + 1)
        t = "%s %s" % (f(-PEAK_TORQUE), f(PEAK_TORQUE))
        lines += [
            '    <motor name="%s_hip_yaw" joint="%s_hip_yaw" ctrlrange="%s"/>' % (n, n, t),
            '    <motor name="%s_hip_pitch" joint="%s_hip_pitch" ctrlrange="%s"/>' % (n, n, t),
            '    <motor name="%s_knee" tendon="%s_knee_belt" ctrlrange="%s"/>' % (n, n, t),
        ]
        for wing in ("a", "b") if has_wings(i) else ():
            lines.append('    <position name="%s_wing_%s" joint="%s_wing_%s" kp="%s" ctrlrange="%s %s" forcerange="%s %s"/>'
                         % (n, wing, n, wing, f(WING_KP), f(WING_RANGE[0]), f(WING_RANGE[1]), f(-WING_TORQUE), f(WING_TORQUE)))
    lines += ['  </actuator>', '  <sensor>',
              '    <accelerometer name="imu_acc" site="imu"/>',
              '    <gyro name="imu_gyro" site="imu"/>']
    for i in range(4):
        n = "limb%d" % (i + 1)
        lines.append('    <touch name="%s_contact" site="%s_foot"/>' % (n, n))
        for wing in ("a", "b") if has_wings(i) else ():   # the bar's load reaches the foot switch too
            lines.append('    <touch name="%s_wing_%s_contact" site="%s_wing_%s"/>' % (n, wing, n, wing))
    for i in range(4):
        n = "limb%d" % (i + 1)
        lines.append('    <rangefinder name="%s_ir" site="%s_ir"/>' % (n, n))
    lines += ['  </sensor>', '</mujoco>', '']
    return "\n".join(l for l in lines if l != '')


def robot_yaml(name, tibia_mass, body_inertia):
    tib_inertia = [v * tibia_mass / TIBIA_MASS for v in TIBIA_INERTIA]
    total = body_mass() + sum(limb_mass(i, tibia_mass) for i in range(4)) + CASTER_COUNT * CASTER_BALL_MASS
    y = [
        "# Generated by robots/generate.py: edit that file, not this one.",
        "# SI units. Frames: B body (x forward, z up, origin on the hip-yaw plane); L_i limb i,",
        "# B rotated by limb_angle_rad about z at hip_pos_B. See docs/notation.md.",
        "name: %s" % name,
        "mjcf: %s.xml" % name,
        "total_mass_kg: %s        # %s" % (f(total), "D Table 4.1" if tibia_mass == TIBIA_MASS else "heavy tibiae, D 4.3.6.3"),
        "nominal_inertia_kgm2: [%s]   # D (4.63), dynamic pose, about the CoM" % ", ".join(f(v) for v in NOMINAL_INERTIA),
        "body_yaw_inertia_kgm2: %s   # body alone; D 4.3.5 averages it with I_zz" % f(body_inertia[2]),
        "physics_dt_s: %s" % f(PHYSICS_DT),
        "leg_kinematics: hip_yaw_pitch_knee   # hip yaw, hip pitch, knee pitch (src/model/leg_kinematics.h)",
        "transmission: belt_knee   # knee module turns q_hip_pitch + q_knee through a belt, D 2",
        "# role: the corner a limb serves in the default heading (x forward, y left).",
        "limbs:",
    ]
    for i in range(4):
        hip, _ = limb_frame(i)
        y.append("  - {name: limb%d, role: %s, hip_pos_B_m: [%s], limb_angle_rad: %s}" % (i + 1, LIMB_ROLES[i], ", ".join(f(v) for v in hip), f(math.radians(LIMB_ANGLES_DEG[i]))))
    jr = {k: math.radians(v) for k, v in JOINT_RANGE_DEG.items()}
    y += [
        "limb_pairs: {biped_stance: [%s], manipulation: [%s]}   # by role; D 5.1, D 5" % (", ".join(BIPED_STANCE_PAIR), ", ".join(MANIPULATION_PAIR)),
        "link_lengths_m: {yaw_to_pitch: %s, femur: %s, tibia: %s}" % (f(L0), f(L1), f(L2)),
        "foot_radius_m: %s" % f(FOOT_RADIUS),
        "# Link inertial parameters in each link's frame (x along the link), for the leg dynamics.",
        "links:",
        "  yaw_link: {mass_kg: %s, com_m: [%s, 0, 0], inertia_kgm2: [%s]}" % (f(YAW_LINK_MASS), f(YAW_LINK_COM), ", ".join(f(v) for v in YAW_LINK_INERTIA)),
        "  femur: {mass_kg: %s, com_m: [%s, 0, 0], inertia_kgm2: [%s]}" % (f(FEMUR_MASS), f(FEMUR_COM), ", ".join(f(v) for v in FEMUR_INERTIA)),
        "  tibia: {mass_kg: %s, com_m: [%s, 0, 0], inertia_kgm2: [%s]}" % (f(tibia_mass), f(TIBIA_COM), ", ".join(f(v) for v in tib_inertia)),
        "joint_armature_kgm2: %s" % f(ARMATURE),
        "joint_damping_nms: %s" % f(JOINT_DAMPING),
        "joint_limits_rad:   # D Table 2.1; the belt-driven knee turns almost a full circle (D Fig. 2.2)",
        "  hip_yaw: [%s, %s]" % (f(-jr["hip_yaw"]), f(jr["hip_yaw"])),
        "  hip_pitch: [%s, %s]" % (f(-jr["hip_pitch"]), f(jr["hip_pitch"])),
        "  knee: [%s, %s]" % (f(-jr["knee"]), f(jr["knee"])),
        "# BEAR modules, 10:1 (D 2.2), torques at the module output. D's spec table is not in",
        "# the text: these are chosen, representative values. Motor angles: hip yaw = q1,",
        "# hip pitch = q2, knee motor = q2 + q3 (belt, D 2), so tau_joint = T^T tau_motor.",
        "actuator:",
        "  gear_ratio: 10",
        "  peak_torque_nm: %s" % f(PEAK_TORQUE),
        "  continuous_torque_nm: %s" % f(CONT_TORQUE),
        "  full_torque_speed_radps: %s   # torque falls linearly above this speed" % f(FULL_TORQUE_SPEED),
        "  no_load_speed_radps: %s" % f(NO_LOAD_SPEED),
        "contact_threshold_n: %s   # foot switch activation, D 4.3.5" % f(CONTACT_THRESHOLD),
        "# Nominal foot-sphere centres p_BF per mode of D 2.1, limb 1..4; stance: 1 on the ground.",
        "modes:",
    ]
    for mode, feet in MODES.items():
        y.append("  %s:" % mode)
        y.append("    base_height_m: %s" % f(MODE_HEIGHT[mode]))
        y.append("    stance: [%s]" % ", ".join(str(s) for s in MODE_STANCE[mode]))
        y.append("    foot_pos_B_m:")
        for p in feet:
            y.append("      - [%s]" % ", ".join(f(v) for v in p))
    w = MPC_WEIGHTS
    y += [
        "# The convex MPC's weights, D Table 4.1: L of D (4.57) on Theta, p, omega, v; alpha on forces.",
        "mpc_weights: {theta: [%s], position: [%s], omega: [%s], velocity: [%s], force: %s}"
        % tuple([", ".join(f(v) for v in w[k]) for k in ("theta", "position", "omega", "velocity")] + [f(w["force"])]),
        "# Optional parts; code asks the model for them.",
        "extras:",
        "  # Two wings per foot of `limbs` on its extra degree of freedom (D 2, D 5.1), each a capsule",
        "  # of radius_m from inner_m to length_m (its tip) along -x of its frame (at the foot centre);",
        "  # deployed (deployed_rad) the pair is a bar of 2 length_m, D 5.1's 24.5 cm, flush with the sole.",
        "  wings: {limbs: [%s], mass_kg: %s, com_m: [%s, 0, 0], inertia_kgm2: [%s], length_m: %s, radius_m: %s, inner_m: %s, range_rad: [%s, %s], deployed_rad: %s, torque_nm: %s}"
        % (", ".join(BIPED_STANCE_PAIR), f(WING_MASS), f(wing_com_x()), ", ".join(f(v) for v in wing_inertia()), f(WING_REACH),
           f(FOOT_RADIUS), f(WING_INNER), f(WING_RANGE[0]), f(WING_RANGE[1]), f(WING_DEPLOYED), f(WING_TORQUE)),
        "  # Passive ball casters under the belly (D 2.1): balls on ball joints, rolling resistance",
        "  # coefficient c_rr (MuJoCo rolling friction c_rr * radius); ring: centres' distance from z.",
        "  casters: {count: %d, radius_m: %s, geom_prefix: %s, ring_radius_m: %s, ball_mass_kg: %s, rolling_resistance: %s}"
        % (CASTER_COUNT, f(CASTER_RADIUS), CASTER_PREFIX, f(CASTER_RING), f(CASTER_BALL_MASS), f(CASTER_RRC)),
        "  ir_sensors: {setback_m: %s}   # on each tibia, looking through the foot" % f(IR_SETBACK),
    ]
    return "\n".join(y) + "\n"


def outputs():
    inertia = fit_body_inertia()
    files = {}
    for name, tibia in (("alphred2", TIBIA_MASS), ("alphred2_heavy_feet", HEAVY_TIBIA_MASS)):
        files[os.path.join(HERE, name, name + ".xml")] = mjcf(name, tibia, inertia)
        files[os.path.join(HERE, name, "robot.yaml")] = robot_yaml(name, tibia, inertia)
    return files


def main():
    check = "--check" in sys.argv[1:]
    stale = []
    for path, text in outputs().items():
        old = open(path).read() if os.path.exists(path) else None
        if old != text:
            stale.append(path)
            if not check:
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "w") as fh:
                    fh.write(text)
    if check and stale:
        print("out of date (run python3 robots/generate.py): " + ", ".join(stale))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
