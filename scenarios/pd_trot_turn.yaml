# D 4.2.2: the position PD controller trotting at 1.0 m/s while turning at 0.5 rad/s on
# 0.2 s phases. Acceptance (issue 4): no fall; yaw-rate tracking RMSE <= 0.1 rad/s.
name: pd_trot_turn
robot: alphred2
duration_s: 20.0
seed: 1
mode: dynamic
gait: {name: trot, stance_s: 0.2, swing_s: 0.2}
controller: pd
pd: {mode: torque, rate_hz: 700}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.3, yaw_rate: 0.15}
  - {t: 1.5, vx: 0.6, yaw_rate: 0.3}
  - {t: 2.0, vx: 0.8, yaw_rate: 0.4}
  - {t: 2.5, vx: 1.0, yaw_rate: 0.5}
