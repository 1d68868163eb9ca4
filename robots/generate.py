#!/usr/bin/env python3
"""Writes robots/<variant>/<variant>.xml (MJCF) and robots/<variant>/robot.yaml from the one
parameter set below, so the simulator's model and the controller's parameters cannot drift.

    python3 robots/generate.py          # rewrite every variant (VARIANTS)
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
# tibia clear of the ground; deployed, the foot sphere fills the bar's middle, and only the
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
# Manipulation end-effectors (D 5.1, Fig. 5.2) on the feet of MANIPULATION_PAIR: the foot's
# extra actuated degree of freedom is a hinge at the foot centre about the tibia's y axis (the
# hip-pitch axis, so it sets the pitch of a clamped box: "allows the robot to control the pitch
# of the box"), carrying a tool frame T (T = the tibia's axes at angle 0). On it: a circular pad
# on the limb's inward side (toward the other limb of the pair when both hip yaws turn the limbs
# towards FACED_LIMB, D 5.3) on a passive hinge about T's x (perpendicular to the actuated axis:
# with the tool upright, x is vertical and the pad yaws to lie flush on a face the leg meets at
# hip-yaw angle alpha, D (5.1)); a smooth hook opposite it (outward); and the IR sensor. D gives
# no tool sizes: chosen here. The pad's centre sits PAD_UP up the tibia from the foot centre so
# its rim stays 2.5 cm above the sole while walking. The tools' mass is part of D's 0.495 kg
# "foot included" tibia (D 4.3.6.3): the tibia body of these limbs is the rest of it, so every
# limb's tibia link (robot.yaml `links.tibia`) is unchanged with the tool at 0 and the tool's
# CoM lies on its hinge axis (no gravity torque on the servo, the limb's CoM independent of it).
FACED_LIMB = "front_left"                # the limb that faces the box (D 5.3 step 1)
TOOL_RANGE = (-2.5, 2.5)                 # rad, the servo's range; 0: the tibia's axes
PAD_RADIUS, PAD_THICKNESS = 0.025, 0.008   # a 5 cm rubber disc
# MuJoCo 2.2.2 meets a cylinder and a box at ONE point, which sits on the disc's rim and wanders
# (a held box pitches and slides, an empty one rolls on the rims): the disc is visual only and
# the pad collides as a thin box, the square inscribed in the disc (it reaches nowhere the disc
# did not), which box-box contact meets at its four corners when flush on a face: the pressure
# centre at the pad's centre (docs/manipulation.md, "The pad's contact").
PAD_CONTACT_HALF = PAD_RADIUS / math.sqrt(2.0)
# Flush needs the pad to follow the face about its other in-face axis too: the one passive hinge
# (about T's x) cannot tilt the pad's normal, which lies along the hip-pitch axis and so tilts
# with the body (0.02 rad on the casters); rigid box-box contact then meets at one edge (2 points,
# 1.8 cm off centre, at 0.005 rad). The rubber's compliance is modelled as a second, stiffer
# passive hinge about T's z through the face's centre (limited to +-0.1 rad; there, it turns the
# face without sliding it on the box): the face's moment lays the pad flush, the pressure
# centre k theta / F off the centre (< 1 mm at 0.02 rad, 4.5 N).
PAD_TILT_RANGE = (-0.1, 0.1)             # rad
PAD_TILT_STIFFNESS = 0.2                 # N m/rad
PAD_UP = 0.03                            # pad centre above the foot centre, along -x of T
PAD_OUT = 0.035                          # pad hinge (its back face) inward of the foot centre, along y
PAD_MASS = 0.02
PAD_RANGE = (-0.6, 0.6)                  # rad, passive yaw of the pad
PAD_STIFFNESS, PAD_DAMPING, PAD_ARMATURE = 0.05, 0.005, 0.0001   # N m/rad, N m s/rad, kg m^2: centres it when free
PAD_FRICTION = 1.0                       # rubber; a package's own friction rules its contacts (priority)
TOOL_MASS = 0.04                         # tool frame, hook and IR sensor on the servo
TOOL_OWN_INERTIA = (5e-6, 5e-6, 5e-6)    # about the tool body's CoM
# The hook: an arm at the pad's height (PAD_UP up the tibia) along the outward y to HOOK_OUT, a
# finger from its end HOOK_FINGER further up: 4.4 cm above the sole with a vertical tibia (at
# the foot centre's height the arm touched pd_slope's 15 degree slope and tripped the robot).
HOOK_RADIUS, HOOK_OUT, HOOK_FINGER = 0.006, 0.05, 0.04
HOOK_UP = PAD_UP
# The Sharp GP2Y0A21YK (D 5.1) on the tool, looking inward along y, IR_RECESS behind the pad's
# face (outward, by the hook) and IR_OFFSET_Z to the side along T's z, so its ray passes beside
# the foot, the tibia and the pad. Its datasheet range is 10-80 cm; recessed 10 cm, the 5 cm
# scan distance of D 5.2.3 reads 15 cm and a pad touching the box reads 10 cm: the sensor never
# works on the fold-back side of its curve while the pad is outside the box (docs/manipulation.md).
IR_RECESS = 0.10
IR_OFFSET_Z = 0.035
IR_MIN_RANGE, IR_MAX_RANGE = 0.10, 0.80  # m, GP2Y0A21YK datasheet
IR_PERIOD = 0.0383                       # s, measurement period 38.3 ms (~26 Hz), datasheet typical
# Magnet latch on the back (D 6.1): the site on the body's top face, the region a package's
# centre must lie over (a 32 cm top; box 4 is 31 x 21.5 cm) and how close its bottom must be.
# D gives neither size nor place. The site sits MAGNET_AHEAD from the centre towards FACED_LIMB,
# its region reaching the top's rim: the held path of the lift puts box 4's centre there, not
# over the centre (the manipulation hip yaws' +-92 deg: docs/manipulation.md "The magnet's place").
MAGNET_RADIUS, LATCH_TOLERANCE = 0.08, 0.01
MAGNET_AHEAD = BODY_RADIUS - MAGNET_RADIUS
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


def magnet_pos():
    """The magnet site on the body's top face, MAGNET_AHEAD towards FACED_LIMB's hip."""
    a = math.radians(LIMB_ANGLES_DEG[LIMB_ROLES.index(FACED_LIMB)])
    return [MAGNET_AHEAD * math.cos(a), MAGNET_AHEAD * math.sin(a), BODY_HALF_HEIGHT]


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


def has_tools(i):
    return LIMB_ROLES[i] in MANIPULATION_PAIR


def inward_sign(i):
    """+1 or -1: the side (along the limb's pitch axis y) facing the pair's other limb when
    both hip yaws turn the limbs towards FACED_LIMB; the pad sits on it, the hook opposite."""
    a_k = math.radians(LIMB_ANGLES_DEG[i])
    a_f = math.radians(LIMB_ANGLES_DEG[LIMB_ROLES.index(FACED_LIMB)])
    # Turned to point at a_f, the limb's y is a_f + 90 deg; its hip lies sin(a_k - a_f) of the
    # hip radius along that y from the line through the centre at a_f.
    return -1.0 if math.sin(a_k - a_f) > 0 else 1.0


def pad_centre_T(i, pad_out=PAD_OUT):
    return [-PAD_UP, inward_sign(i) * (pad_out + PAD_THICKNESS / 2), 0.0]


def pad_face_T(i, pad_out=PAD_OUT):
    """Distance from the foot centre to the pad's contact face along the inward y."""
    return pad_out + PAD_THICKNESS


def tibia_link_inertia(tibia_mass, pad_out=PAD_OUT):
    """The tibia link's principal inertia (robot.yaml links.tibia): D's tibia, foot and tools
    included, scaled with its mass; a pad further inward than PAD_OUT adds its arm's share, the
    pad's mass moved from PAD_OUT to pad_out about the tibia's x and z (else the tibia body of a
    tool limb, the link less the tools, would have a negative inertia about its axis)."""
    extra = PAD_MASS * ((pad_out + PAD_THICKNESS / 2) ** 2 - (PAD_OUT + PAD_THICKNESS / 2) ** 2)
    t = [v * tibia_mass / TIBIA_MASS for v in TIBIA_INERTIA]
    return [t[0] + extra, t[1], t[2] + extra]


def tool_com_T(i, pad_out=PAD_OUT):
    """The tool body's CoM in T: it balances the pad's in x so that their joint CoM lies on
    the hinge axis (T's y); along y it sits outward, by the hook and the sensor."""
    c = pad_centre_T(i, pad_out)
    return [-PAD_MASS * c[0] / TOOL_MASS, -inward_sign(i) * 0.02, 0.0]


def pad_own_inertia():
    """Disc about its centre, axes of T (its axis along y)."""
    side = PAD_MASS * (3 * PAD_RADIUS ** 2 + PAD_THICKNESS ** 2) / 12
    return (side, PAD_MASS * PAD_RADIUS ** 2 / 2, side)


def point_inertia(m, d):
    rr = sum(v * v for v in d)
    return [[m * ((rr if a == b else 0.0) - d[a] * d[b]) for b in range(3)] for a in range(3)]


def mat_add(a, b, sign=1.0):
    return [[a[r][c] + sign * b[r][c] for c in range(3)] for r in range(3)]


def tool_composite(i, pad_out=PAD_OUT):
    """(mass, com_T, inertia about the com in T's axes) of the tool and its pad at angles 0."""
    m = TOOL_MASS + PAD_MASS
    ct, cp = tool_com_T(i, pad_out), pad_centre_T(i, pad_out)
    com = [(TOOL_MASS * ct[k] + PAD_MASS * cp[k]) / m for k in range(3)]
    inertia = mat_add(diag(TOOL_OWN_INERTIA), point_inertia(TOOL_MASS, [ct[k] - com[k] for k in range(3)]))
    inertia = mat_add(inertia, diag(pad_own_inertia()))
    inertia = mat_add(inertia, point_inertia(PAD_MASS, [cp[k] - com[k] for k in range(3)]))
    return m, com, inertia


def tibia_remainder(i, tibia_mass, pad_out=PAD_OUT):
    """The tibia body of a tool limb: D's tibia (foot and tools included) less the tools at
    angle 0, as (mass, com in the tibia frame, full inertia about it)."""
    tib_inertia = tibia_link_inertia(tibia_mass, pad_out)
    mt, ct_T, it = tool_composite(i, pad_out)
    ct = [L2 + ct_T[0], ct_T[1], ct_T[2]]   # T sits at the foot centre, the tibia's axes at 0
    m = tibia_mass - mt
    c_tib = [TIBIA_COM, 0.0, 0.0]
    com = [(tibia_mass * c_tib[k] - mt * ct[k]) / m for k in range(3)]
    whole = mat_add(diag(tib_inertia), point_inertia(tibia_mass, [c_tib[k] - com[k] for k in range(3)]))
    rest = mat_add(whole, mat_add(it, point_inertia(mt, [ct[k] - com[k] for k in range(3)])), -1.0)
    check_inertia(rest, "tibia remainder of limb %d" % (i + 1))
    return m, com, rest


def check_inertia(a, what):
    d = [a[k][k] for k in range(3)]
    for k in range(3):
        if d[k] <= 0 or d[k] > d[(k + 1) % 3] + d[(k + 2) % 3]:
            raise ValueError("%s: no physical inertia %s" % (what, a))
    det = (a[0][0] * (a[1][1] * a[2][2] - a[1][2] ** 2) - a[0][1] * (a[0][1] * a[2][2] - a[1][2] * a[0][2])
           + a[0][2] * (a[0][1] * a[1][2] - a[1][1] * a[0][2]))
    if det <= 0 or a[0][0] * a[1][1] - a[0][1] ** 2 <= 0:
        raise ValueError("%s: inertia not positive definite %s" % (what, a))


def full_inertia(a):
    """MJCF fullinertia order: Ixx Iyy Izz Ixy Ixz Iyz."""
    return (a[0][0], a[1][1], a[2][2], a[0][1], a[0][2], a[1][2])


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


# The robots written: (folder, tibia mass, pad hinge inward of the foot centre). The third is
# the Table 5.1 study's robot change (docs/manipulation.md): the pad's face 15 cm inward of the
# foot instead of 4.3 cm (PAD_OUT 0.142 + PAD_THICKNESS), the IR sensor following it (IR_RECESS
# behind the face), so that with the legs parallel (hip yaw +-90 deg) the pads stand
# 0.40 - 2 x 0.15 = 10 cm apart, D 5.4's smallest width; everything else is alphred2's.
INWARD_PAD_OUT = 0.142
VARIANTS = (("alphred2", TIBIA_MASS, PAD_OUT), ("alphred2_heavy_feet", HEAVY_TIBIA_MASS, PAD_OUT),
            ("alphred2_inward_pads", TIBIA_MASS, INWARD_PAD_OUT))


# ---------------------------------------------------------------- writers
def f(v):
    # 12 decimals: the MJCF and robot.yaml must agree far below the 1e-9 m the kinematics
    # tests ask for (6 decimals put the limb quaternions 1e-6 rad off the yaml's angles).
    if abs(v) < 1e-12:
        return "0"
    return ("%.12f" % v).rstrip("0").rstrip(".")

def vec(v):
    return " ".join(f(x) for x in v)


def tibia_inertial(i, tibia_mass, tib_inertia, pad_out):
    if not has_tools(i):
        return '            <inertial pos="%s 0 0" mass="%s" diaginertia="%s"/>' % (f(TIBIA_COM), f(tibia_mass), vec(tib_inertia))
    m, com, inertia = tibia_remainder(i, tibia_mass, pad_out)
    return '            <inertial pos="%s" mass="%s" fullinertia="%s"/>' % (vec(com), f(m), vec(full_inertia(inertia)))


def tool_lines(i, n, pad_out):
    """The manipulation end-effector of limb i: tool body on the actuated foot hinge, the pad
    on its passive hinge, the hook, the IR sensor's site."""
    s = inward_sign(i)
    mt, ct, it = tool_composite(i, pad_out)
    c_tool, c_pad = tool_com_T(i, pad_out), pad_centre_T(i, pad_out)
    tool_inertia = mat_add(mat_add(it, point_inertia(mt, [ct[k] - c_tool[k] for k in range(3)])),
                           mat_add(diag(pad_own_inertia()), point_inertia(PAD_MASS, [c_pad[k] - c_tool[k] for k in range(3)])), -1.0)
    check_inertia(tool_inertia, "tool of limb %d" % (i + 1))
    ir = [0.0, -s * (IR_RECESS - pad_face_T(i, pad_out)), IR_OFFSET_Z]
    return [
        '            <body name="%s_tool" pos="%s 0 0">' % (n, f(L2)),
        '              <joint name="%s_tool" class="tool" type="hinge" axis="0 1 0"/>' % n,
        '              <inertial pos="%s" mass="%s" fullinertia="%s"/>' % (vec(c_tool), f(TOOL_MASS), vec(full_inertia(tool_inertia))),
        '              <geom name="%s_hook_arm" type="capsule" fromto="%s %s 0 %s %s 0" size="%s" rgba="0.7 0.7 0.75 1"/>'
        % (n, f(-HOOK_UP), f(-s * 0.016), f(-HOOK_UP), f(-s * HOOK_OUT), f(HOOK_RADIUS)),
        '              <geom name="%s_hook" type="capsule" fromto="%s %s 0 %s %s 0" size="%s" rgba="0.7 0.7 0.75 1"/>'
        % (n, f(-HOOK_UP), f(-s * HOOK_OUT), f(-HOOK_UP - HOOK_FINGER), f(-s * HOOK_OUT), f(HOOK_RADIUS)),
        '              <site name="%s_ir" pos="%s" zaxis="0 %s 0"/>' % (n, vec(ir), f(s)),
        '              <body name="%s_pad" pos="%s %s 0">' % (n, f(-PAD_UP), f(s * pad_out)),
        '                <joint name="%s_pad" class="pad" type="hinge" axis="1 0 0"/>' % n,
        '                <joint name="%s_pad_tilt" class="pad_tilt" type="hinge" pos="0 %s 0" axis="0 0 1"/>' % (n, f(s * PAD_THICKNESS)),
        '                <inertial pos="0 %s 0" mass="%s" diaginertia="%s"/>' % (f(s * PAD_THICKNESS / 2), f(PAD_MASS), vec(pad_own_inertia())),
        '                <geom name="%s_pad" type="cylinder" fromto="0 0 0 0 %s 0" size="%s" contype="0" conaffinity="0" rgba="0.1 0.1 0.1 1"/>'
        % (n, f(s * PAD_THICKNESS), f(PAD_RADIUS)),
        '                <geom name="%s_pad_contact" type="box" pos="0 %s 0" size="%s %s %s" condim="4" friction="%s 0.01 0.0001" rgba="0.1 0.1 0.1 0"/>'
        % (n, f(s * PAD_THICKNESS / 2), f(PAD_CONTACT_HALF), f(PAD_THICKNESS / 2), f(PAD_CONTACT_HALF), f(PAD_FRICTION)),
        '              </body>',
        '            </body>',
    ]


def mjcf(name, tibia_mass, body_inertia, pad_out=PAD_OUT):
    tib_inertia = tibia_link_inertia(tibia_mass, pad_out)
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
        '    <!-- The tool servo is the wings\' (the same foot module, D 5.1); the pad turns freely but for a weak centring spring. -->',
        '    <default class="tool"><joint damping="%s" armature="%s" range="%s %s"/></default>' % (f(WING_DAMPING), f(WING_ARMATURE), f(TOOL_RANGE[0]), f(TOOL_RANGE[1])),
        '    <default class="pad"><joint damping="%s" armature="%s" stiffness="%s" range="%s %s"/></default>'
        % (f(PAD_DAMPING), f(PAD_ARMATURE), f(PAD_STIFFNESS), f(PAD_RANGE[0]), f(PAD_RANGE[1])),
        '    <!-- The pad rubber\'s tilt compliance about T\'s z (robots/generate.py PAD_TILT_*): it lies flush on a face. -->',
        '    <default class="pad_tilt"><joint damping="%s" armature="%s" stiffness="%s" range="%s %s"/></default>'
        % (f(PAD_DAMPING), f(PAD_ARMATURE), f(PAD_TILT_STIFFNESS), f(PAD_TILT_RANGE[0]), f(PAD_TILT_RANGE[1])),
        '  </default>',
        '  <worldbody>',
        '    <body name="body" pos="0 0 %s">' % f(NOMINAL_HEIGHT),
        '      <freejoint name="root"/>',
        '      <inertial pos="0 0 0" mass="%s" fullinertia="%s"/>' % (f(body_mass()), vec(body_inertia)),
        '      <geom name="body" type="cylinder" size="%s %s" rgba="0.85 0.55 0.15 1"/>' % (f(BODY_RADIUS), f(BODY_HALF_HEIGHT)),
        '      <site name="imu" pos="0 0 0"/>',
        '      <site name="magnet" pos="%s" type="cylinder" size="%s 0.002"/>' % (vec(magnet_pos()), f(MAGNET_RADIUS)),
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
            tibia_inertial(i, tibia_mass, tib_inertia, pad_out),
            '            <geom name="%s_tibia" type="capsule" fromto="0.03 0 0 %s 0 0" size="0.015"/>' % (n, f(L2 - FOOT_RADIUS)),
            '            <geom name="%s_foot" type="sphere" pos="%s 0 0" size="%s" rgba="0.1 0.1 0.1 1"/>' % (n, f(L2), f(FOOT_RADIUS)),
            '            <site name="%s_foot" pos="%s 0 0" type="sphere" size="%s"/>' % (n, f(L2), f(FOOT_RADIUS * 1.1)),
        ]
        if has_tools(i):
            lines += tool_lines(i, n, pad_out)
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
        if has_tools(i):
            lines.append('    <position name="%s_tool" joint="%s_tool" kp="%s" ctrlrange="%s %s" forcerange="%s %s"/>'
                         % (n, n, f(WING_KP), f(TOOL_RANGE[0]), f(TOOL_RANGE[1]), f(-WING_TORQUE), f(WING_TORQUE)))
    lines += ['  </actuator>', '  <sensor>',
              '    <accelerometer name="imu_acc" site="imu"/>',
              '    <gyro name="imu_gyro" site="imu"/>']
    for i in range(4):
        n = "limb%d" % (i + 1)
        lines.append('    <touch name="%s_contact" site="%s_foot"/>' % (n, n))
        for wing in ("a", "b") if has_wings(i) else ():   # the bar's load reaches the foot switch too
            lines.append('    <touch name="%s_wing_%s_contact" site="%s_wing_%s"/>' % (n, wing, n, wing))
    lines += ['  </sensor>', '</mujoco>', '']
    return "\n".join(l for l in lines if l != '')


def robot_yaml(name, tibia_mass, body_inertia, pad_out=PAD_OUT):
    tib_inertia = tibia_link_inertia(tibia_mass, pad_out)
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
        "  # Manipulation end-effectors of `limbs` (D 5.1, Fig. 5.2): a servo hinge (the foot's extra degree",
        "  # of freedom) at the foot centre about the tibia's y, frame T = the tibia's axes at angle 0; a pad",
        "  # (disc of pad_radius_m, pad_thickness_m; it collides as the inscribed square, MJCF <limb>_pad_contact,",
        "  # and tilts on a stiff passive hinge <limb>_pad_tilt about T's z, the rubber's compliance)",
        "  # centred pad_up_m up the tibia (-x of T), its contact face",
        "  # pad_face_m from the foot centre on side pad_side (+1: +y of T) of each limb of `limbs`, on a",
        "  # passive hinge about T's x (range pad_range_rad); a hook opposite: arm at the pad's height out to",
        "  # hook_out_m, finger hook_finger_m further up the tibia, radius hook_radius_m. mass_kg: tool and pad, CoM on the hinge",
        "  # axis, part of links.tibia (the tibia body carries the rest). The pads face each other when",
        "  # both hip yaws turn the limbs towards faced_limb (D 5.3).",
        "  manipulation_tools: {limbs: [%s], pad_side: [%s], faced_limb: %s, range_rad: [%s, %s], torque_nm: %s, mass_kg: %s, pad_radius_m: %s, pad_thickness_m: %s, pad_up_m: %s, pad_face_m: %s, pad_range_rad: [%s, %s], hook_out_m: %s, hook_finger_m: %s, hook_radius_m: %s}"
        % (", ".join(MANIPULATION_PAIR), ", ".join("%d" % inward_sign(LIMB_ROLES.index(r)) for r in MANIPULATION_PAIR), FACED_LIMB,
           f(TOOL_RANGE[0]), f(TOOL_RANGE[1]), f(WING_TORQUE), f(TOOL_MASS + PAD_MASS), f(PAD_RADIUS), f(PAD_THICKNESS), f(PAD_UP),
           f(pad_face_T(0, pad_out)), f(PAD_RANGE[0]), f(PAD_RANGE[1]), f(HOOK_OUT), f(HOOK_FINGER), f(HOOK_RADIUS)),
        "  # Sharp GP2Y0A21YK on each tool (D 5.1), MJCF site <limb>_ir: its ray along the site's z, the",
        "  # inward y of T, starts recess_m behind the pad's face and offset_z_m along T's z (beside the",
        "  # pad). Datasheet: range window [min_range_m, max_range_m], one measurement every period_s.",
        "  ir_sensors: {limbs: [%s], recess_m: %s, offset_z_m: %s, min_range_m: %s, max_range_m: %s, period_s: %s}"
        % (", ".join(MANIPULATION_PAIR), f(IR_RECESS), f(IR_OFFSET_Z), f(IR_MIN_RANGE), f(IR_MAX_RANGE), f(IR_PERIOD)),
        "  # Magnet latch on the back (D 6.1: magnets in the package and on the robot's top): MJCF site",
        "  # `magnet` at pos_B_m on the body's top face; it holds a package whose bottom lies within",
        "  # latch_tolerance_m of the face and whose centre lies within radius_m of the site, when commanded.",
        "  magnet: {pos_B_m: [%s], radius_m: %s, latch_tolerance_m: %s}" % (", ".join(f(v) for v in magnet_pos()), f(MAGNET_RADIUS), f(LATCH_TOLERANCE)),
    ]
    return "\n".join(y) + "\n"


def outputs():
    inertia = fit_body_inertia()
    files = {}
    for name, tibia, pad_out in VARIANTS:
        files[os.path.join(HERE, name, name + ".xml")] = mjcf(name, tibia, inertia, pad_out)
        files[os.path.join(HERE, name, "robot.yaml")] = robot_yaml(name, tibia, inertia, pad_out)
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
