#!/usr/bin/env python3
"""Tests of robots/generate.py, the single source of robots/*/robot.yaml and the MJCF: the
limb roles sit where the hips are, the mode pairs are the modes' feet, and what it writes
says so (checked against the geometry and the MJCF text, not against the constants alone)."""
import math
import os
import re
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "robots"))
import generate  # noqa: E402


class Roles(unittest.TestCase):
    def test_roles_are_the_corners_of_the_hips(self):
        self.assertEqual(sorted(generate.LIMB_ROLES),
                         ["front_left", "front_right", "hind_left", "hind_right"])
        for i, role in enumerate(generate.LIMB_ROLES):
            hip, _ = generate.limb_frame(i)
            self.assertEqual(hip[0] > 0, role.startswith("front"), role)
            self.assertEqual(hip[1] > 0, role.endswith("left"), role)

    def test_biped_stance_pair_is_the_biped_feet_and_manipulation_the_others(self):
        by_role = {r: i for i, r in enumerate(generate.LIMB_ROLES)}
        down = {i for i, s in enumerate(generate.MODE_STANCE["biped"]) if s == 1}
        self.assertEqual({by_role[r] for r in generate.BIPED_STANCE_PAIR}, down)
        self.assertEqual({by_role[r] for r in generate.MANIPULATION_PAIR}, set(range(4)) - down)

    def test_trot_diagonals_are_opposite_through_the_centre(self):
        by_role = {r: i for i, r in enumerate(generate.LIMB_ROLES)}
        for a, b in (("front_left", "hind_right"), ("front_right", "hind_left")):
            ha, _ = generate.limb_frame(by_role[a])
            hb, _ = generate.limb_frame(by_role[b])
            self.assertLess(math.hypot(ha[0] + hb[0], ha[1] + hb[1]), 1e-12)


class Written(unittest.TestCase):
    def setUp(self):
        self.files = generate.outputs()

    def yaml(self, robot):
        return self.files[os.path.join(generate.HERE, robot, "robot.yaml")]

    def test_every_limb_line_carries_its_role(self):
        for robot in ("alphred2", "alphred2_heavy_feet"):
            lines = [l for l in self.yaml(robot).splitlines() if l.startswith("  - {name: limb")]
            self.assertEqual(len(lines), 4)
            for i, line in enumerate(lines):
                self.assertIn("name: limb%d, role: %s," % (i + 1, generate.LIMB_ROLES[i]), line)
            self.assertIn("limb_pairs: {biped_stance: [front_left, hind_right], "
                          "manipulation: [hind_left, front_right]}", self.yaml(robot))

    def test_mpc_weights_are_d_table_4_1(self):
        m = re.search(r"^mpc_weights: \{theta: \[(.*?)\], position: \[(.*?)\], omega: \[(.*?)\], "
                      r"velocity: \[(.*?)\], force: (\S+)\}", self.yaml("alphred2"), re.M)
        self.assertIsNotNone(m)
        vals = [[float(v) for v in g.split(",")] for g in m.groups()[:4]]
        self.assertEqual(vals, [[1, 1, 1], [3, 3, 50], [0, 0, 0], [0.27, 0.27, 0]])
        self.assertEqual(float(m.group(5)), 1e-6)

    def test_extras_match_the_mjcf(self):
        xml = self.files[os.path.join(generate.HERE, "alphred2", "alphred2.xml")]
        y = self.yaml("alphred2")
        casters = re.findall(r'<geom name="%s\d+" type="sphere" size="([^"]+)"' % generate.CASTER_PREFIX, xml)
        m = re.search(r"casters: \{count: (\d+), radius_m: (\S+), geom_prefix: (\w+),", y)
        self.assertEqual(int(m.group(1)), len(casters))
        self.assertEqual({float(c) for c in casters}, {float(m.group(2))})
        self.assertEqual(m.group(3), generate.CASTER_PREFIX)
        self.assertEqual(len(re.findall(r'<joint name="limb\d_wing_[ab]"', xml)), 4)
        # The IR sensors and the tools are on the manipulation pair only (D 5.1).
        tool_limbs = sorted(int(n) for n in re.findall(r'<body name="limb(\d)_tool"', xml))
        self.assertEqual(tool_limbs, sorted(generate.LIMB_ROLES.index(r) + 1 for r in generate.MANIPULATION_PAIR))
        self.assertEqual(sorted(int(n) for n in re.findall(r'<site name="limb(\d)_ir"', xml)), tool_limbs)
        self.assertIn("manipulation_tools: {limbs: [hind_left, front_right], pad_side: [-1, 1],", y)
        self.assertIn("wings: {limbs: [front_left, hind_right], mass_kg: 0.025,", y)


    def test_robot_geoms_collide_with_the_terrain_and_with_each_other(self):
        # MuJoCo: geoms a and b make contacts when a.contype & b.conaffinity or b.contype &
        # a.conaffinity. The terrain (src/sim/arena.cc) is contype 0, conaffinity 1.
        def touch(a, b):
            return bool(a[0] & b[1]) or bool(b[0] & a[1])
        for robot in ("alphred2", "alphred2_heavy_feet"):
            xml = self.files[os.path.join(generate.HERE, robot, robot + ".xml")]
            m = re.search(r'<default>\s*<joint [^>]*/>\s*(?:<!--.*?-->\s*)?<geom contype="(\d+)" conaffinity="(\d+)"', xml, re.S)
            self.assertIsNotNone(m, robot)
            geom = (int(m.group(1)), int(m.group(2)))
            terrain = (0, 1)
            self.assertTrue(touch(geom, terrain), robot)
            self.assertTrue(touch(geom, geom), robot)          # self-collision
            self.assertFalse(touch(terrain, terrain), robot)
            # No geom overrides the default bits but the pads' visual discs, which collide not at
            # all (the pad collides as <limb>_pad_contact), and the only pairs excluded are each
            # foot's two wings: every other pair MuJoCo does not filter as parent and child can meet.
            visual = re.findall(r'<geom name="(\w+)_pad" type="cylinder" [^>]*contype="0" conaffinity="0"', xml)
            self.assertEqual(sorted(visual), sorted("limb%d" % (generate.LIMB_ROLES.index(r) + 1) for r in generate.MANIPULATION_PAIR), robot)
            self.assertEqual(len(re.findall(r"contype=", xml)), 1 + len(visual), robot)
            excluded = re.findall(r'<exclude body1="(\w+)" body2="(\w+)"/>', xml)
            winged = [i + 1 for i in range(4) if generate.LIMB_ROLES[i] in generate.BIPED_STANCE_PAIR]
            self.assertEqual(sorted(excluded), [("limb%d_wing_a" % i, "limb%d_wing_b" % i) for i in winged], robot)


class Casters(unittest.TestCase):
    """The belly casters (D 2.1): balls on ball joints, rolling resistance c_rr as MuJoCo's
    rolling friction c_rr * r, the mass taken from the body (total D Table 4.1), and the
    only part of the robot under the belly."""

    def setUp(self):
        self.files = generate.outputs()
        self.xml = self.files[os.path.join(generate.HERE, "alphred2", "alphred2.xml")]
        self.yaml = self.files[os.path.join(generate.HERE, "alphred2", "robot.yaml")]

    def test_each_caster_is_a_ball_on_a_ball_joint_with_rolling_friction(self):
        m = re.search(r"casters: \{count: (\d+), radius_m: (\S+), geom_prefix: (\w+), ring_radius_m: (\S+), "
                      r"ball_mass_kg: (\S+), rolling_resistance: (\S+)\}", self.yaml)
        self.assertIsNotNone(m)
        count, radius, c_rr = int(m.group(1)), float(m.group(2)), float(m.group(6))
        self.assertGreaterEqual(c_rr, 0.01)   # the realistic range
        self.assertLessEqual(c_rr, 0.02)
        bodies = re.findall(r'<body name="caster(\d)" pos="([^"]+)">\s*<joint name="caster\d_ball" type="ball" '
                            r'damping="0" armature="0"/>\s*<inertial pos="0 0 0" mass="([^"]+)" diaginertia="([^"]+)"/>'
                            r'\s*<geom name="caster\d" type="sphere" size="([^"]+)" priority="1" condim="6" '
                            r'friction="0 0 ([^"]+)"', self.xml)
        self.assertEqual(len(bodies), count)
        ring = float(m.group(4))
        for k, pos, mass, inertia, size, roll in bodies:
            x, y, z = (float(v) for v in pos.split())
            self.assertAlmostEqual(math.hypot(x, y), ring, places=9)
            self.assertAlmostEqual(float(size), radius)
            # torque mu_roll N at the floor, over the radius: F = c_rr N.
            self.assertAlmostEqual(float(roll) / radius, c_rr, places=9)
            # solid nylon sphere: m = rho 4/3 pi r^3, I = 2/5 m r^2.
            self.assertAlmostEqual(float(mass), 1140.0 * 4.0 / 3.0 * math.pi * radius ** 3, places=9)
            self.assertAlmostEqual(float(mass), float(m.group(5)), places=9)
            for i in inertia.split():
                self.assertAlmostEqual(float(i), 0.4 * float(mass) * radius ** 2, places=12)

    def test_the_balls_are_the_lowest_part_of_the_body_and_hips(self):
        half = float(re.search(r'<geom name="body" type="cylinder" size="\S+ ([^"]+)"', self.xml).group(1))
        hip_r = float(re.search(r'<geom name="limb1_yaw_link" type="capsule" fromto="[^"]+" size="([^"]+)"', self.xml).group(1))
        for pos, size in re.findall(r'<body name="caster\d" pos="([^"]+)">.*?<geom name="caster\d" type="sphere" size="([^"]+)"',
                                    self.xml, re.S):
            bottom = float(pos.split()[2]) - float(size)
            self.assertLess(bottom, -half - 0.03)      # 3 cm under the belly
            self.assertLess(bottom, -hip_r - 0.03)     # and under the hips (on the z = 0 plane)
        # Sitting on the balls puts the body origin at the caster pose's height.
        caster_z = float(re.search(r'<body name="caster1" pos="\S+ \S+ ([^"]+)"', self.xml).group(1))
        self.assertAlmostEqual(generate.MODE_HEIGHT["caster"], -caster_z + generate.CASTER_RADIUS, places=12)

def mat_vec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


class Wings(unittest.TestCase):
    """The wings' geometry, read back from the MJCF text and placed by the generator's own
    forward kinematics in the biped pose (not from the constants that wrote it)."""

    def setUp(self):
        self.xml = generate.outputs()[os.path.join(generate.HERE, "alphred2", "alphred2.xml")]
        self.by_role = {r: i for i, r in enumerate(generate.LIMB_ROLES)}

    def capsule(self, limb, wing):
        m = re.search(r'<geom name="limb%d_wing_%s" type="capsule" fromto="([^"]+)" size="([^"]+)"' % (limb + 1, wing), self.xml)
        self.assertIsNotNone(m)
        v = [float(x) for x in m.group(1).split()]
        return v[:3], v[3:], float(m.group(2))

    def axis(self, limb, wing):
        m = re.search(r'<joint name="limb%d_wing_%s" class="wing" type="hinge" axis="([^"]+)"' % (limb + 1, wing), self.xml)
        return [float(x) for x in m.group(1).split()]

    def tibia_frame(self, i, mode):
        q = generate.nominal_joints(mode)[i]
        hip, r_limb = generate.limb_frame(i)
        r_yaw = generate.mat_mul(r_limb, generate.rot_z(q[0]))
        r_fem = generate.mat_mul(r_yaw, generate.rot_y(q[1]))
        r_tib = generate.mat_mul(r_fem, generate.rot_y(q[2]))
        p_fem = generate.add(hip, mat_vec(r_yaw, [generate.L0, 0, 0]))
        p_tib = generate.add(p_fem, mat_vec(r_fem, [generate.L1, 0, 0]))
        foot = generate.add(p_tib, mat_vec(r_tib, [generate.L2, 0, 0]))
        return foot, r_tib

    def segment_world(self, i, wing, w, mode="biped"):
        """The capsule's axis end points and radius in B, wing joint at angle w."""
        foot, r_tib = self.tibia_frame(i, mode)
        a, b, r = self.capsule(i, wing)
        ax = self.axis(i, wing)
        rot = generate.rot_z(w * ax[2])   # the hinge axis is +-z of the tibia
        pa = generate.add(foot, mat_vec(r_tib, mat_vec(rot, a)))
        pb = generate.add(foot, mat_vec(r_tib, mat_vec(rot, b)))
        return pa, pb, r

    def test_only_the_biped_stance_pair_has_wings(self):
        for role, i in self.by_role.items():
            has = '<joint name="limb%d_wing_a"' % (i + 1) in self.xml
            self.assertEqual(has, role in generate.BIPED_STANCE_PAIR, role)

    def test_deployed_bar_is_24_5_cm_flush_with_the_sole_and_across_the_feet_line(self):
        sole = -generate.NOMINAL_HEIGHT   # B's z of the ground in the biped pose
        feet = [generate.MODES["biped"][self.by_role[r]] for r in generate.BIPED_STANCE_PAIR]
        line = [feet[1][k] - feet[0][k] for k in range(2)]
        for role in generate.BIPED_STANCE_PAIR:
            i = self.by_role[role]
            ends = []
            for wing in ("a", "b"):
                pa, pb, r = self.segment_world(i, wing, generate.WING_DEPLOYED)
                # Lower edge of the capsule: its axis is horizontal, so both ends sit r above the sole.
                self.assertAlmostEqual(pa[2] - r, sole, delta=1e-4)
                self.assertAlmostEqual(pb[2] - r, sole, delta=1e-4)
                ends.append(pb)
                # Across the line between the feet: perpendicular to it.
                d = [pb[k] - pa[k] for k in range(2)]
                self.assertAlmostEqual((d[0] * line[0] + d[1] * line[1]) / math.hypot(*d) / math.hypot(*line), 0.0, delta=1e-4)
            # The two wings point opposite ways: tip to tip (rounded ends included) 24.5 cm, D 5.1.
            tip_to_tip = math.dist(ends[0], ends[1]) + 2 * r
            self.assertAlmostEqual(tip_to_tip, 0.245, delta=1e-4)

    def test_bar_stays_flush_at_other_body_heights(self):
        # The capsule's axis passes through the foot centre along the pitch axis: a tibia tilt
        # (another body height) turns it about itself.
        for height in (0.30, 0.50):
            p = generate.MODES["biped"]
            i = self.by_role[generate.BIPED_STANCE_PAIR[0]]
            hip, r = generate.limb_frame(i)
            target = [p[i][0], p[i][1], -(height - generate.FOOT_RADIUS)]
            q = generate.leg_ik(mat_vec(generate.transpose(r), [target[k] - hip[k] for k in range(3)]))
            r_yaw = generate.mat_mul(r, generate.rot_z(q[0]))
            r_tib = generate.mat_mul(generate.mat_mul(r_yaw, generate.rot_y(q[1])), generate.rot_y(q[2]))
            for wing in ("a", "b"):
                a, b, rad = self.capsule(i, wing)
                ax = self.axis(i, wing)
                rot = generate.rot_z(generate.WING_DEPLOYED * ax[2])
                for pt in (a, b):
                    z = target[2] + mat_vec(r_tib, mat_vec(rot, pt))[2] - rad
                    self.assertAlmostEqual(z, -height, delta=1e-4)

    def test_stowed_wings_stay_above_the_sole(self):
        for role in generate.BIPED_STANCE_PAIR:
            i = self.by_role[role]
            for mode in ("omni", "dynamic", "biped"):
                sole = -generate.MODE_HEIGHT[mode]
                for wing in ("a", "b"):
                    pa, pb, r = self.segment_world(i, wing, 0.0, mode)
                    self.assertGreater(min(pa[2], pb[2]) - r, sole + 0.005, (role, mode))


class Tools(unittest.TestCase):
    """The manipulation pair's tools (D 5.1): pads that face each other, a tool mass balanced on
    its hinge, clear of the ground and of the IR ray; and the whole robot's mass, D Table 4.1."""

    def setUp(self):
        files = generate.outputs()
        self.xml = files[os.path.join(generate.HERE, "alphred2", "alphred2.xml")]
        self.yaml = files[os.path.join(generate.HERE, "alphred2", "robot.yaml")]

    def test_pads_face_each_other_when_the_pair_turns_to_the_faced_limb(self):
        # Independent of inward_sign's formula: turn each limb's x to the faced limb's angle
        # and see which side of its pitch axis points at the other limb's hip.
        a_f = math.radians(generate.LIMB_ANGLES_DEG[generate.LIMB_ROLES.index(generate.FACED_LIMB)])
        i, k = (generate.LIMB_ROLES.index(r) for r in generate.MANIPULATION_PAIR)
        for me, other in ((i, k), (k, i)):
            y_W = (math.cos(a_f + math.pi / 2), math.sin(a_f + math.pi / 2))
            hip, _ = generate.limb_frame(me)
            hip_o, _ = generate.limb_frame(other)
            towards = (hip_o[0] - hip[0]) * y_W[0] + (hip_o[1] - hip[1]) * y_W[1]
            self.assertEqual(generate.inward_sign(me), 1.0 if towards > 0 else -1.0)

    def test_tool_mass_is_part_of_the_tibia_and_balanced_on_its_hinge(self):
        for i in range(4):
            if not generate.has_tools(i):
                continue
            m, com, _ = generate.tool_composite(i)
            self.assertAlmostEqual(com[0], 0.0, delta=1e-15)
            self.assertAlmostEqual(com[2], 0.0, delta=1e-15)
            mr, _, _ = generate.tibia_remainder(i, generate.TIBIA_MASS)
            self.assertAlmostEqual(mr + m, generate.TIBIA_MASS, delta=1e-15)

    def test_pad_and_hook_stay_above_the_sole_standing(self):
        # With a vertical tibia (T's x down), the pad's lowest rim point and the hook's arm.
        self.assertGreater(generate.PAD_UP - generate.PAD_RADIUS, -generate.FOOT_RADIUS + 0.02)
        self.assertGreater(generate.HOOK_UP - generate.HOOK_RADIUS, -generate.FOOT_RADIUS + 0.03)

    def test_ir_ray_misses_the_tool_foot_and_tibia(self):
        # The ray runs along y at x = 0, z = IR_OFFSET_Z of T: clear of the foot sphere and the
        # tibia capsule (both on T's x axis), of the pad disc (centre at x = -PAD_UP, z = 0) at
        # any passive yaw, and of the hook (on T's x-y plane).
        z = generate.IR_OFFSET_Z
        self.assertGreater(z, generate.FOOT_RADIUS)
        self.assertGreater(z, 0.015)   # the tibia capsule's radius
        self.assertGreater(math.hypot(generate.PAD_UP, z), generate.PAD_RADIUS + generate.PAD_THICKNESS)
        self.assertGreater(z, generate.HOOK_RADIUS)   # the hook lies in T's x-y plane
        self.assertGreaterEqual(generate.IR_RECESS - generate.pad_face_T(0), generate.HOOK_OUT)

    def test_total_mass_is_d_table_4_1(self):
        masses = [float(v) for v in re.findall(r'<inertial [^>]*mass="([^"]+)"', self.xml)]
        self.assertAlmostEqual(sum(masses), 17.55, places=9)
        self.assertAlmostEqual(float(re.search(r"^total_mass_kg: (\S+)", self.yaml, re.M).group(1)), 17.55, places=9)


if __name__ == "__main__":
    unittest.main()
