# mpc_trot.yaml on the UKF instead of the EKF (issue 5: the UKF reported beside the EKF).
name: mpc_trot_ukf
robot: alphred2
duration_s: 20.0
seed: 1
mode: dynamic
gait: {name: trot, stance_s: 0.25, swing_s: 0.25}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
estimator: ukf
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.4}
