# D 4.2.2: the position PD controller trotting at 1.5 m/s on 0.18 s phases.
# Acceptance (issue 4): no fall; mean speed over the last 3 s >= 1.4 m/s.
name: pd_trot_fast
robot: alphred2
duration_s: 10.0
seed: 1
mode: dynamic
gait: {name: trot, stance_s: 0.18, swing_s: 0.18}
controller: pd
pd: {mode: torque, rate_hz: 700}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.3}
  - {t: 1.5, vx: 0.6}
  - {t: 2.0, vx: 0.9}
  - {t: 2.5, vx: 1.2}
  - {t: 3.0, vx: 1.5}
