# The scenario example of DESIGN.md "Public contracts", verbatim: it must always load.
name: trot_push
robot: alphred2                 # a folder under robots/, or a path
duration_s: 8.0
seed: 1
ground: {friction: 1.0}         # the plane's and the terrain's friction coefficient
terrain:                        # list; a plane is always there
  - {type: box, pos: [1.5, 0.0, 0.02], size: [0.4, 1.0, 0.04]}   # centre, full sizes
  - {type: step, x: 2.0, height: 0.14}                             # plateau from x on
  - {type: slope, x: 3.0, angle_deg: 15}
  - {type: random_blocks, min: [0.5, -1.0], max: [4.0, 1.0], size: 0.2,
     height: [0.02, 0.04], seed: 3}
mode: dynamic                   # omni | dynamic | caster | tripod | biped
gait: {name: trot, stance_s: 0.25, swing_s: 0.25}   # walk | trot | pace | bound | amble | pronk | flying_trot
controller: mpc                 # mpc | pd
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
pd: {mode: torque}              # position | torque, when controller is pd
planner: straight_line          # straight_line | zmp_qp | nlp
estimator: ground_truth         # ground_truth | ekf | ukf
sensors: {imu_noise: true, contact_delay_s: 0.005}   # realistic defaults; switch parts off
commands:                       # piecewise constant, held until the next entry
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, vx: 0.4}
disturbances:
  - {t: 4.0, type: impulse, delta_v: [0.0, 0.7, 0.0]}          # body velocity change, m/s
  - {t: 6.0, type: push, force: [0.0, -150.0, 0.0], duration_s: 0.1}
