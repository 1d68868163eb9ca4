# D 4.3.6.1: trotting in place, a lateral push gives the body 0.7 m/s in +Y, and 2.5 s later
# 0.7 m/s in -Y. Acceptance (issue 3): no fall; within 1.5 s of each push the speed is back
# within 0.1 m/s of the command (zero).
name: mpc_push
robot: alphred2
duration_s: 8.0
seed: 1
mode: dynamic
gait: {name: trot, stance_s: 0.25, swing_s: 0.25}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0, vy: 0.0}
disturbances:
  - {t: 3.0, type: impulse, delta_v: [0.0, 0.7, 0.0]}
  - {t: 5.5, type: impulse, delta_v: [0.0, -0.7, 0.0]}
