# Issue 17: mpc_trot.yaml with the MPC at 1 kHz (every control tick) instead of 250 Hz; must hold and
# track at least as well as at 250 Hz (MpcScenarios.OneKilohertzTracksAtLeastAsWellAs250Hz).
# D 4.3.6.1: trot with 0.25 s stance and swing at 0.4 m/s on the convex MPC with swing-leg
# dynamics. Acceptance (issue 3): no fall, velocity tracking RMSE <= 0.05 m/s. Issue 5, on the
# EKF: velocity RMSE <= 0.05 m/s, roll / pitch RMSE <= 0.01 rad, drift <= 3 % of distance.
name: mpc_trot_1khz
robot: alphred2
duration_s: 20.0
seed: 1
mode: dynamic
gait: {name: trot, stance_s: 0.25, swing_s: 0.25}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 1000}
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.4}
