# Written by scripts/manip_table_5_1.py write (edit the script, not this file).
# D Table 5.1 box 3, 39 x 32 x 27 cm, empty: 0.317 kg (0.5 kg/m^2 cardboard over its surface).
# Length along the faced limb's heading.
# Placed with its near face 0.65 m out on the heading: nearer, the standing faced leg is inside it.
# The belly pick-up of scenarios/pick_box4.yaml.
name: table_5_1_box3
robot: alphred2_inward_pads
duration_s: 60.0
seed: 1
mode: omni
gait: {name: stand, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
packages:
  - {name: box3, size: [0.390, 0.320, 0.270], mass_kg: 0.317, pos: [0.5773, 0.5970, 0.1350], yaw_deg: 44.7, friction: 0.6}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.5, mode: caster}
tasks:
  - {t: 4.5, type: pick, package: box3}
