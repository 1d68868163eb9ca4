# D 4.2.2: the position PD controller trotting at 0.5 m/s up a 15 degree slope, across a
# 1 m top and down again. Acceptance (issue 4): no fall.
name: pd_slope
robot: alphred2
duration_s: 16.0
seed: 1
terrain:
  - {type: slope, x: 1.0, angle_deg: 15, length_m: 1.5, top_m: 1.0}
mode: dynamic
gait: {name: trot, stance_s: 0.2, swing_s: 0.2}
controller: pd
pd: {mode: torque, rate_hz: 700}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.25}
  - {t: 1.5, vx: 0.5}
