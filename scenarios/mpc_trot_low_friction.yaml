# mpc_trot.yaml on low friction (mu = 0.3, below D Table 4.1's 0.4 that the MPC assumes): feet
# slip now and then (up to ~2.5 cm in a stance), on the contact estimator. Acceptance (issue 5):
# no fall, and the EKF's estimate recovers from the slips: velocity RMSE <= 0.05 m/s, drift <= 3 % of distance.
name: mpc_trot_low_friction
robot: alphred2
duration_s: 20.0
seed: 1
ground: {friction: 0.3}
mode: dynamic
gait: {name: trot, stance_s: 0.25, swing_s: 0.25}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.4}
