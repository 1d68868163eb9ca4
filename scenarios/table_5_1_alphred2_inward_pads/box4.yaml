# Written by scripts/manip_table_5_1.py write (edit the script, not this file).
# D Table 5.1 box 4, 31 x 21.5 x 14 cm, empty: 0.140 kg (0.5 kg/m^2 cardboard over its surface).
# Given width x length: its ends are the clamped (sprung y) faces.
# Placed with its near face 0.5475 m out on the heading as the body sits, as box 4's in pick_box4.
# The belly pick-up of scenarios/pick_box4.yaml.
name: table_5_1_box4
robot: alphred2_inward_pads
duration_s: 60.0
seed: 1
mode: omni
gait: {name: stand, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
packages:
  - {name: box4, size: [0.215, 0.310, 0.140], mass_kg: 0.140, pos: [0.4452, 0.4604, 0.0700], yaw_deg: 44.7, friction: 0.6}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.5, mode: caster}
tasks:
  - {t: 4.5, type: pick, package: box4}
