# A slip case of issue 13's acceptance: box 4 (D Table 5.1, 31 x 21.5 x 14 cm, 1 kg, the faces of
# scenarios/pick_box4.yaml) with a slippery surface, friction 0.2 against everything it touches
# (the pads too: a package's own friction rules its contacts, sim/package.h). At the grip of the
# lift, 0.95 of the flex force, 2 mu F ~ 6 N against the 9.8 N it weighs (at friction 0.6 the same
# box is lifted onto the back): it slips at the lift-off, the slip watch sets it down and
# releases it, and the pick ends `failed` with that reason (docs/manipulation.md "The slip cases").
name: pick_box4_slippery
robot: alphred2
duration_s: 60.0
seed: 1
mode: omni
gait: {name: stand, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
packages:
  - {name: box4, size: [0.215, 0.31, 0.14], mass_kg: 1.0, pos: [0.4452, 0.4604, 0.07], yaw_deg: 44.7, friction: 0.2}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.5, mode: caster}
tasks:
  - {t: 4.5, type: pick, package: box4}
