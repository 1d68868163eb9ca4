# Issue 13's biped shelf pick (D 5.3, D 5.4): box 4 (D Table 5.1's 31 x 21.5 x 14 cm) with
# 1.5 kg on a 1.02 m shelf, to be picked up in biped mode and set down on a 0.145 m platform
# (the issue's reading of D 5.4's "0.0145 m"; docs/manipulation.md "The biped shelf pick").
# D 5.3: the box higher than the ground, the robot stands in biped on the limb facing the box
# (front_left, 45 deg) and the one opposite; the side limbs (hind_left, front_right) scan and
# clamp. The shelf stands on the ground with its corner towards the robot (terrain boxes are
# axis-aligned, the faced limb's heading is the diagonal), clear of omni's front leg (its knee
# stands 0.55 m out on the heading, its foot's far edge 0.46 m; the corner at 0.62 m); box 4's
# clamped 31 cm faces across the heading, its centre 0.74 m out, resting on the shelf's corner
# (its CoM 0.12 m inside it).
# From the biped at its highest body (0.56 m) the pads reach the faces' centres at 1.09 m only
# with the box's centre within 0.393 m along the heading, its near face then 0.285 m out at most,
# inside the faced stance foot (0.32 m at the biped pose, 0.359 m as the body stands): a shelf
# standing on the ground is out of reach. The pick is refused before contact with that reason, the
# geometry in summary.json tasks[0].grasp; the robot keeps its balance on the two bars. (It stays
# in biped; the exit after it is biped_shelf_exit_ekf.yaml, which completes since the twelfth
# session: docs/modes.md "The exit on the EKF".)
name: biped_shelf_pick
robot: alphred2
duration_s: 22.0
seed: 1
mode: omni
estimator: ekf
terrain:
  - {type: box, pos: [0.738406, 0.738406, 0.51], size: [0.6, 0.6, 1.02]}     # the shelf: corner 0.62 m out
  - {type: box, pos: [0.85, -0.85, 0.0725], size: [0.4, 0.4, 0.145]}        # the platform, beside the right diagonal
packages:
  - {name: box4, size: [0.215, 0.31, 0.14], mass_kg: 1.5, pos: [0.523259, 0.523259, 1.09], yaw_deg: 45.0, friction: 0.6}
commands:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, mode: biped}       # entry: wings down, two quasi-static steps, free limbs up (~13 s)
tasks:
  - {t: 16.0, type: pick, package: box4}
