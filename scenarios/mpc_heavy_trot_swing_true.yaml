# D 4.3.6.3, Fig. 4.14: trot with 2.02 kg tibiae, swing-leg dynamics in the MPC: true.
# Acceptance (issue 3): with swing dynamics no fall and a lower yaw-error RMSE than without.
name: mpc_heavy_trot_swing_true
robot: alphred2_heavy_feet
duration_s: 10.0
seed: 1
mode: dynamic
gait: {name: trot, stance_s: 0.25, swing_s: 0.25}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.4}
