# The belly pick-up of box 4 (issue 13, D 5.3), box 4 = D Table 5.1's nominal 31 x 21.5 x 14 cm,
# on the ground in front of the faced limb (front_left, 45 deg), its 31 cm across the heading:
# the manipulation pair (limbs 2 and 4) can clamp it only there (its 21.5 cm width needs a hip
# yaw of 93.1 deg, past D Table 2.1's +-92 deg; docs/manipulation.md "Which boxes the geometry
# can grasp"). Given as 0.215 x 0.31 x 0.14 m so that its sprung y faces are the clamped ones.
# Its centre 0.655 m out on the heading as the body sits after lying down (the sit moves it
# 2 cm back), clear of the faced limb's parked foot. From omni the robot lies down on its belly
# casters, then the pick: the geometry check, the IR scan (D 5.2.3), the auto-clamp (D 5.2.1),
# the lift-off and the pause that weighs it (D 5.2.4), the lift onto the back with the faced limb
# folded out of the way (task/lift_path.h) and the magnet latch (D 6.1): the pick ends `ok` with
# the box latched at 0-1 kg. The lift grips with 0.95 of the auto-clamp's flex force (D 5.2.1's
# "appropriate clamping force"), under the faces' 15 N yield so that the box keeps the width the
# back needs: at 2 kg and more it slips at the lift-off, the box is set down and the pick ends
# `failed` (docs/manipulation.md "The lift"; with stiffer faces the box lifts off and is weighed,
# and the tip check sets it down: scenarios/pick_box4_stiff.yaml). The mass is a scenario
# override (packages[0].mass_kg: 0.1, 1, 2, 3 kg in tests/scenarios/manip_pick_scenario_test.cc).
name: pick_box4
robot: alphred2
duration_s: 60.0
seed: 1
mode: omni
gait: {name: stand, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
packages:
  - {name: box4, size: [0.215, 0.31, 0.14], mass_kg: 2.0, pos: [0.4452, 0.4604, 0.07], yaw_deg: 44.7, friction: 0.6}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.5, mode: caster}
tasks:
  - {t: 4.5, type: pick, package: box4}
