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
WING_MASS, WING_LENGTH = 0.025, 0.08     # two wings per foot, D 2 / D 5.1
WING_SIDE_OFFSET = 0.022               # stowed beside the tibia, clear of the IR ray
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
BODY_RADIUS, BODY_HALF_HEIGHT = 0.16, 0.06
JOINT_RANGE_DEG = {"hip_yaw": 92.0, "hip_pitch": 92.0, "knee": 170.0}  # D Table 2.1; knee: D Fig. 2.2
ARMATURE = 0.006                         # reflected rotor inertia at the output, 10:1 (D 2.2)
JOINT_DAMPING = 0.05                     # N m s / rad, bearing and belt losses
# BEAR module at its 10:1 output (D 2.2; D's Table 2.2 is not in the text): chosen values.
PEAK_TORQUE, CONT_TORQUE = 32.0, 11.0    # N m
FULL_TORQUE_SPEED, NO_LOAD_SPEED = 12.0, 28.0  # rad/s: full torque below, zero at no-load
WING_TORQUE, WING_KP = 2.0, 4.0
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
    wing_com = add(p_foot, mat_vec(r_tib, [-WING_LENGTH / 2, 0, 0]))  # stowed along the tibia
    return [
        (YAW_LINK_MASS, add(hip, mat_vec(r_yaw, [YAW_LINK_COM, 0, 0])), r_yaw, YAW_LINK_INERTIA),
        (FEMUR_MASS, add(p_fem, mat_vec(r_fem, [FEMUR_COM, 0, 0])), r_fem, FEMUR_INERTIA),
        (tibia_mass, add(p_tib, mat_vec(r_tib, [TIBIA_COM, 0, 0])), r_tib, tib_inertia),
        (WING_MASS, wing_com, r_tib, wing_inertia()),
        (WING_MASS, wing_com, r_tib, wing_inertia()),
    ]


def wing_inertia():
    rod = WING_MASS * WING_LENGTH ** 2 / 12
    return (1e-6, rod, rod)


def body_mass():
    return TOTAL_MASS - 4 * (YAW_LINK_MASS + FEMUR_MASS + TIBIA_MASS + 2 * WING_MASS) - CASTER_COUNT * CASTER_BALL_MASS


def caster_pos(k):
    """Centre of caster ball k (0-based) in the body frame."""
    a = math.radians(360.0 / CASTER_COUNT * k)
    return [CASTER_RING * math.cos(a), CASTER_RING * math.sin(a), -(BODY_HALF_HEIGHT + 0.01)]


def caster_bodies():
    """(mass, com_B, R_B, inertia_diag) of each caster ball: a solid sphere."""
    i = 0.4 * CASTER_BALL_MASS * CASTER_RADIUS ** 2
    return [(CASTER_BALL_MASS, caster_pos(k), diag([1, 1, 1]), (i, i, i)) for k in range(CASTER_COUNT)]


def fit_body_inertia():
    """Body inertia about its origin (its CoM) so the whole robot matches D (4.63)."""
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
    body = [NOMINAL_INERTIA[k] - legs[k][k] for k in range(3)]
    for k in range(3):
        others = body[(k + 1) % 3] + body[(k + 2) % 3]
        if body[k] <= 0 or body[k] > others:
            raise ValueError("no physical body inertia fits D (4.63): %s" % body)
    return body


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
        '    <default class="wing"><joint damping="0.01" armature="0.0001" range="%s %s"/></default>' % (f(WING_RANGE[0]), f(WING_RANGE[1])),
        '  </default>',
        '  <worldbody>',
        '    <body name="body" pos="0 0 %s">' % f(NOMINAL_HEIGHT),
        '      <freejoint name="root"/>',
        '      <inertial pos="0 0 0" mass="%s" diaginertia="%s"/>' % (f(body_mass()), vec(body_inertia)),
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
            lines += [
                '            <body name="%s_wing_%s" pos="%s 0 0">' % (n, wing, f(L2)),
                '              <joint name="%s_wing_%s" class="wing" type="hinge" axis="0 0 %d"/>' % (n, wing, sign),
                '              <inertial pos="%s 0 0" mass="%s" diaginertia="%s"/>' % (f(-WING_LENGTH / 2), f(WING_MASS), vec(wing_inertia())),
                '              <geom name="%s_wing_%s" type="box" pos="%s %s 0" size="%s 0.004 0.012" rgba="0.6 0.6 0.65 1"/>' % (n, wing, f(-WING_LENGTH / 2), f(sign * WING_SIDE_OFFSET), f(WING_LENGTH / 2)),
                '            </body>',
            ]
        lines += ['          </body>', '        </body>', '      </body>']
    lines += ['    </body>', '  </worldbody>', '  <contact>',
              '    <!-- A foot\'s two wings hinge side by side on it: they are not parts a transition',
              '         brings together, and a touchdown\'s rattle would make them chatter. -->']
    for i in range(4):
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
        for wing in ("a", "b"):
            lines.append('    <position name="%s_wing_%s" joint="%s_wing_%s" kp="%s" ctrlrange="%s %s" forcerange="%s %s"/>'
                         % (n, wing, n, wing, f(WING_KP), f(WING_RANGE[0]), f(WING_RANGE[1]), f(-WING_TORQUE), f(WING_TORQUE)))
    lines += ['  </actuator>', '  <sensor>',
              '    <accelerometer name="imu_acc" site="imu"/>',
              '    <gyro name="imu_gyro" site="imu"/>']
    for i in range(4):
        n = "limb%d" % (i + 1)
        lines.append('    <touch name="%s_contact" site="%s_foot"/>' % (n, n))
    for i in range(4):
        n = "limb%d" % (i + 1)
        lines.append('    <rangefinder name="%s_ir" site="%s_ir"/>' % (n, n))
    lines += ['  </sensor>', '</mujoco>', '']
    return "\n".join(l for l in lines if l != '')


def robot_yaml(name, tibia_mass, body_inertia):
    tib_inertia = [v * tibia_mass / TIBIA_MASS for v in TIBIA_INERTIA]
    total = body_mass() + 4 * (YAW_LINK_MASS + FEMUR_MASS + tibia_mass + 2 * WING_MASS) + CASTER_COUNT * CASTER_BALL_MASS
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
        "  # Two wings per foot on its extra degree of freedom (D 2, D 5.1); frame at the foot centre.",
        "  wings: {mass_kg: %s, com_m: [%s, 0, 0], inertia_kgm2: [%s], length_m: %s, range_rad: [%s, %s], torque_nm: %s}"
        % (f(WING_MASS), f(-WING_LENGTH / 2), ", ".join(f(v) for v in wing_inertia()), f(WING_LENGTH),
           f(WING_RANGE[0]), f(WING_RANGE[1]), f(WING_TORQUE)),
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
