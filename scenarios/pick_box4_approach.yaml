# The belly pick-up of box 4 after the approach (issue 13, D 5.3 steps 1-2: the robot "positions
# itself relative to the box", then lies on its belly): box 4 (D Table 5.1's 31 x 21.5 x 14 cm, 1 kg)
# on the ground turned 10 deg from the pose the pads need and 4 cm off the place the pick lays its
# lift out for (scenarios/pick_box4.yaml's: the centre 0.655 m out on the faced limb's heading as
# the body lies), where lying down as the robot stands the pick would refuse it (more than 10 deg:
# "position the robot first"). The approach (behavior/manip_approach.h) trots in omni to the pose
# that faces the box, its sit's 2 cm shift aimed for, stops and lies down on the casters; the pick
# (requested at 2 s, taken once the robot lies at rest) then scans, clamps, weighs and lifts the box
# onto the back as in pick_box4. The box's pose is the package's scenario pose (the a-priori
# information the pick uses), seen through the EKF. Sweep: sweeps/manip_pick_box4_approach.yaml.
name: pick_box4_approach
robot: alphred2
duration_s: 80.0
seed: 1
mode: omni
gait: {name: stand, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
packages:
  - {name: box4, size: [0.215, 0.31, 0.14], mass_kg: 1.0, pos: [0.4852, 0.4304, 0.07], yaw_deg: 54.7, friction: 0.6}
commands:
  - {t: 0.0, vx: 0.0}
tasks:
  - {t: 1.0, type: approach, package: box4}
  - {t: 2.0, type: pick, package: box4}
