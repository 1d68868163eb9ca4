# Box 4 (D Table 5.1, 31 x 21.5 x 14 cm) with 2 kg as scenarios/pick_box4.yaml places it, its
# faces stiffer: they yield at 32.7 N instead of the default cardboard's 15 N. The reading: D 5.4
# lifted box 4 from empty to 3 kg and "the weight in this box was increased until the box slipped"
# at the auto-clamp's grip (D 5.2.1-5.2.2), so D's box 4 held 3 kg and slipped at the next
# kilogram: at mu 0.6, 2 mu F_y = 4 kg g. With that box the lift-off holds (the grip is 0.95 of
# the flex force), the pause weighs it, and the tip check (task/tip_margin.h) finds the whole CoM
# past the casters' front edge once the faced limb would fold: the box is set down and the pick
# ends `failed` with that reason (docs/manipulation.md "The tip check"). The mass is overridden
# in tests/scenarios/manip_pick_scenario_test.cc (2 and 3 kg).
name: pick_box4_stiff
robot: alphred2
duration_s: 60.0
seed: 1
mode: omni
gait: {name: stand, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
packages:
  - {name: box4, size: [0.215, 0.31, 0.14], mass_kg: 2.0, pos: [0.4452, 0.4604, 0.07], yaw_deg: 44.7, friction: 0.6, compliance: {yield_n: 32.7}}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.5, mode: caster}
tasks:
  - {t: 4.5, type: pick, package: box4}
