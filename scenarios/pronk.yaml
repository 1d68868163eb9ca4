# Pronking (issue 12 item 6, D Fig. 2.4e) through the mode machine, on the EKF: from omni's
# stance into the dynamic stance one foot at a time, then all four feet push and leave the
# ground together (the MPC with the flight stages in its horizon, landing by the limb state
# machines), in place, then forward at 0.5 m/s (the mode ramps the command at 0.5 m/s^2),
# then it lands, settles and walks its feet back to omni's stance.
# Acceptance (tests/behavior/pronk_scenario_test.cc): pronks in place for 5 s and forward at
# 0.5 m/s for 5 s; every hop has a flight phase >= 0.05 s with all four feet off
# (ground-truth contact forces); both transitions complete; no fall.
name: pronk
robot: alphred2
duration_s: 33.0
seed: 1
mode: omni
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
estimator: ekf
log_rate_hz: 1000
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, mode: pronk}
  - {t: 15.0, vx: 0.5}
  - {t: 21.5, vx: 0.0, mode: omni}
