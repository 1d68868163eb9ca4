# D 3.3.1: up onto and over a 0.14 m cinder block on the ZMP CoM QP (planner: zmp_qp), the
# footholds from the vision footstep adjuster on the depth camera's elevation map
# (docs/perception.md), not hand-placed: nominal footholds on the block's edges move onto
# its top or onto the floor, and the step-height limit keeps them reachable. Checked by
# tests/scenarios/planner_scenarios_test.cc: no fall, the robot ends past the block.
name: zmp_cinder_block
robot: alphred2
duration_s: 16.0
seed: 1
mode: dynamic
gait: {name: trot, stance_s: 0.3, swing_s: 0.3}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
planner: zmp_qp
planning: {timing: fixed, latency_s: 0.05}
terrain:
  - {type: box, pos: [1.6, 0.0, 0.07], size: [1.2, 1.4, 0.14]}
camera: {}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.8, vx: 0.2}
