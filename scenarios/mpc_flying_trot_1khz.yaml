# Issue 17: mpc_flying_trot.yaml with the MPC at 1 kHz (every control tick) instead of 250 Hz; must hold and
# track at least as well as at 250 Hz (MpcScenarios.OneKilohertzTracksAtLeastAsWellAs250Hz).
# D 4.3.6.2: flying trot, 0.12 s stance and 0.16 s swing (a flight phase each half cycle),
# ramping to 1.0 m/s. Acceptance (issue 3): no fall; mean speed over the last 3 s >= 0.95 m/s.
name: mpc_flying_trot_1khz
robot: alphred2
duration_s: 10.0
seed: 1
mode: dynamic
gait: {name: flying_trot, stance_s: 0.12, swing_s: 0.16}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 1000}
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.2}
  - {t: 1.5, vx: 0.4}
  - {t: 2.0, vx: 0.6}
  - {t: 2.5, vx: 0.8}
  - {t: 3.0, vx: 1.0}
