# Written by scripts/manip_table_5_1.py write (edit the script, not this file).
# D Table 5.1 box 9, 16 x 13.2 x 11 cm, empty: 0.090 kg (the face model's floor; 0.5 kg/m^2 cardboard would be 0.053 kg).
# Length along the faced limb's heading.
# Placed with its near face 0.5475 m out on the heading as the body sits, as box 4's in pick_box4.
# The belly pick-up of scenarios/pick_box4.yaml.
name: table_5_1_box9
robot: alphred2
duration_s: 60.0
seed: 1
mode: omni
gait: {name: stand, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
packages:
  - {name: box9, size: [0.160, 0.132, 0.110], mass_kg: 0.090, pos: [0.4261, 0.4406, 0.0550], yaw_deg: 44.7, friction: 0.6}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.5, mode: caster}
tasks:
  - {t: 4.5, type: pick, package: box9}
