# A slip case of issue 13's acceptance: box 4 (D Table 5.1, 31 x 21.5 x 14 cm) with 5 kg, as
# scenarios/pick_box4.yaml places it (the same faces: yield 15 N, friction 0.6). The lift grips
# with 0.95 of the auto-clamp's flex force (D 5.2.1-5.2.2), 2 mu F ~ 18 N against the 49 N it
# weighs: the box slips at the lift-off (D 5.4: "all failures were due to insufficient grasping
# force"), the slip watch sees the pads close (task/slip_detector.h), the box is set down and
# released, and the pick ends `failed` with that reason (docs/manipulation.md "The slip cases").
name: pick_box4_heavy
robot: alphred2
duration_s: 60.0
seed: 1
mode: omni
gait: {name: stand, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
packages:
  - {name: box4, size: [0.215, 0.31, 0.14], mass_kg: 5.0, pos: [0.4452, 0.4604, 0.07], yaw_deg: 44.7, friction: 0.6}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.5, mode: caster}
tasks:
  - {t: 4.5, type: pick, package: box4}
