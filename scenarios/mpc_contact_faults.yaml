# Issue 5: the 0.4 m/s MPC trot of mpc_trot.yaml with faulty foot switches (D 4.3.5): a false
# 20 ms closure in 10 % of swings, anywhere from 20 to 200 ms into the swing, and closures
# reported 10 ms late on top of the 5 ms delay. Acceptance: no fall with the contact
# estimator (contact_estimator: fused). The same with `contact_estimator: switch` is run by
# tests/scenarios/contact_scenarios_test.cc and reported beside it.
name: mpc_contact_faults
robot: alphred2
duration_s: 20.0
seed: 1
mode: dynamic
gait: {name: trot, stance_s: 0.25, swing_s: 0.25}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
estimator: ekf
contact_estimator: fused
sensors:
  contact_delay_s: 0.005
  contact_touchdown_delay_s: 0.010
  contact_false_swing_fraction: 0.1
  contact_false_pulse_s: 0.02
  contact_false_pulse_start_s: [0.02, 0.2]
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.4}
