# Written by scripts/manip_table_5_1.py write (edit the script, not this file).
# D Table 5.1 box 8, 22 x 21 x 13.5 cm, empty: 0.104 kg (0.5 kg/m^2 cardboard over its surface).
# Length along the faced limb's heading.
# Placed with its near face 0.5475 m out on the heading as the body sits, as box 4's in pick_box4.
# The belly pick-up of scenarios/pick_box4.yaml.
name: table_5_1_box8
robot: alphred2
duration_s: 60.0
seed: 1
mode: omni
gait: {name: stand, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
packages:
  - {name: box8, size: [0.220, 0.210, 0.135], mass_kg: 0.104, pos: [0.4469, 0.4622, 0.0675], yaw_deg: 44.7, friction: 0.6}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.5, mode: caster}
tasks:
  - {t: 4.5, type: pick, package: box8}
