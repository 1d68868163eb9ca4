# Issue 5: the 0.4 m/s MPC trot on low friction (mu = 0.3 against D Table 4.1's 0.4, which the
# MPC's friction cones assume), so stance feet slip. Acceptance: no fall. (Once the EKF lands:
# the estimate recovers after the slips; this file then runs with estimator: ekf.)
name: mpc_low_friction
robot: alphred2
duration_s: 20.0
seed: 1
ground: {friction: 0.3}
mode: dynamic
gait: {name: trot, stance_s: 0.25, swing_s: 0.25}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
estimator: ground_truth
contact_estimator: fused
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.4}
