# Tripod mode (D 2.1, Fig. 2.4b) on the EKF: from omni's stance into the tripod (three feet
# walked one at a time into an equilateral triangle, the CoM kept inside the support polygon,
# the fourth limb lifted), the free limb presses on a wall (a terrain box) with 60 N for 3 s,
# then strikes a plate at 1 m/s (D's karate board: another box), and back to omni.
# Acceptance (issue 12 item 5): press force RMSE <= 10 % (MuJoCo's contact force on the
# foot), no stance foot slips more than 1 cm, |roll|, |pitch| <= 0.1 rad, strike >= 1 m/s
# with its peak contact force in summary.json, both transitions ok, no fall.
name: tripod_press
robot: alphred2
duration_s: 30.0
seed: 1
# MuJoCo's soft friction creeps under a steady sideways force (docs/scenarios.md "ground").
ground: {friction: 1.0, friction_cone: elliptic, impratio: 10}
terrain:
  - {type: box, pos: [0.6, -0.3, 0.3], size: [0.1, 0.4, 0.6]}     # the wall: face at x = 0.55
  - {type: box, pos: [0.56, -0.62, 0.4], size: [0.02, 0.2, 0.3]}  # the board: face at x = 0.55
mode: omni
controller: mpc
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, mode: tripod}
  - {t: 20.0, mode: omni}
tasks:
  - {t: 9.0, type: press, limb: 4, point: [0.55, -0.25, 0.3], direction: [1, 0, 0], force_n: 60, duration_s: 3}
  - {type: strike, limb: 4, point: [0.55, -0.55, 0.4], direction: [1, 0, 0], speed_mps: 1.0}
