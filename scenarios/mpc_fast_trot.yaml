# Beyond D (D 4.3.6.2 stopped at 1.0 m/s on kinematic limits): trot at 1.5 m/s.
# Acceptance (issue 3): no fall.
name: mpc_fast_trot
robot: alphred2
duration_s: 10.0
seed: 1
mode: dynamic
gait: {name: trot, stance_s: 0.2, swing_s: 0.2}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.3}
  - {t: 1.5, vx: 0.6}
  - {t: 2.0, vx: 0.9}
  - {t: 2.5, vx: 1.2}
  - {t: 3.0, vx: 1.5}
