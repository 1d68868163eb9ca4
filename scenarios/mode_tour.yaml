# Issue 12 item 7: the mode tour in one run, on the EKF (D 2.1: every change goes through
# omni). Lying on the belly casters -> rise to omni -> the dynamic stance (quasi-static, one
# foot at a time) -> trot 1 m -> omni -> tripod: the free limb presses 60 N on a wall ->
# omni -> biped on the winged feet, balancing with the free limbs moving -> omni -> caster:
# sit onto the casters, roll 5 m (backwards, away from the wall), brake -> rise to omni.
# Each request comes a little after the previous mode is expected back in omni; a request
# made during a transition waits for it (docs/modes.md "The machine").
# Acceptance: every transition completes, no fall, the timeline in summary.json; with
# `--video --plots`: video.mp4 and plots/modes.png. tests/scenarios/mode_tour_test.cc.
name: mode_tour
robot: alphred2
duration_s: 130.0
seed: 1
start: lying
mode: omni
gait: {name: trot, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
ground: {friction: 1.0, friction_cone: elliptic, impratio: 10}   # the tripod's press holds its feet (docs/modes.md "Tripod")
terrain:
  - {type: box, pos: [1.6, -0.25, 0.3], size: [0.1, 0.3, 0.6]}   # the wall: face at x = 1.55, after the 1 m trot
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 3.0, mode: dynamic}
  - {t: 11.0, gait: trot, vx: 0.4}
  - {t: 13.5, vx: 0.0}
  - {t: 15.0, mode: omni}
  - {t: 25.0, mode: tripod}
  - {t: 45.0, mode: omni}
  - {t: 55.0, mode: biped}
  - {t: 85.0, mode: omni}
  - {t: 100.0, mode: caster}
  - {t: 104.0, vx: -1.5}
  - {t: 107.5, vx: 0.0}
  - {t: 112.0, mode: omni}
tasks:
  - {t: 34.0, type: press, limb: 4, point: [1.55, -0.25, 0.3], direction: [1, 0, 0], force_n: 60, duration_s: 3}
