# Pronking (issue 12 item 6, D Fig. 2.4e): all four feet push and leave the ground together,
# on the MPC (flight stages in its horizon) and the EKF. Acceptance: pronks in place for 5 s,
# then forward at 0.5 m/s for 5 s; every hop has a flight phase >= 0.05 s with all four feet
# off (ground-truth contact forces); no fall (tests/behavior/pronk_scenario_test.cc).
name: pronk
duration_s: 11.8
seed: 1
mode: pronk
gait: {name: pronk, stance_s: 0.25, swing_s: 0.15}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
estimator: ekf
log_rate_hz: 1000
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 5.8, vx: 0.25}
  - {t: 6.3, vx: 0.5}
