# D 4.2.2: the position PD controller trotting at 0.6 m/s over scattered blocks 2-4 cm high
# that cover 4 m. Acceptance (issue 4): no fall; all of it crossed.
name: pd_blocks
robot: alphred2
duration_s: 14.0
seed: 1
terrain:
  - {type: random_blocks, min: [0.8, -1.0], max: [4.8, 1.0], size: 0.2, height: [0.02, 0.04], seed: 3}
mode: dynamic
gait: {name: trot, stance_s: 0.2, swing_s: 0.2}
controller: pd
pd: {mode: torque, rate_hz: 700}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, vx: 0.3}
  - {t: 1.5, vx: 0.6}
