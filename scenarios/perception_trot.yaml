# The depth camera and elevation map on a 0.4 m/s trot (the MPC of mpc_trot.yaml) towards a
# 0.04 m obstacle (D 3.5) and a field of 2-4 cm blocks to the left: what `alphred bench
# perception` records its depth frames, poses and nominal footholds from
# (docs/perception.md). The run ends before the robot reaches the obstacle: the controller
# is blind; the frames are what matters here.
name: perception_trot
robot: alphred2
duration_s: 6.0
seed: 1
mode: dynamic
gait: {name: trot, stance_s: 0.25, swing_s: 0.25}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
estimator: ground_truth
terrain:
  - {type: box, pos: [2.6, 0.0, 0.02], size: [0.3, 1.0, 0.04]}
  - {type: random_blocks, min: [0.6, 0.45], max: [3.0, 1.25], size: 0.2, height: [0.02, 0.04], seed: 3}
camera: {}                      # the D435-class defaults: 160 x 90, 30 Hz, 87 x 58 deg, 45 deg down
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.4}
