# Issue 12 item 7: the mode tour in one run, on the EKF (D 2.1: every change goes through
# omni). Today's build: lying on the belly casters -> rise to omni -> the dynamic stance
# (quasi-static, one foot at a time) -> trot 1 m -> back to omni. The caster, tripod and
# biped legs of the tour (omni -> tripod press -> omni -> biped balance -> omni -> caster
# roll 5 m -> omni) join as their modes land (docs/modes.md): a request for a mode this build
# does not have is a load error, not a silent skip.
# Acceptance: every transition completes, no fall, the timeline in summary.json; with
# `--video --plots`: video.mp4 and plots/modes.png.
name: mode_tour
robot: alphred2
duration_s: 27.0
seed: 1
start: lying
mode: omni
gait: {name: trot, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 3.0, mode: dynamic}
  - {t: 11.0, gait: trot, vx: 0.4}
  - {t: 13.5, vx: 0.0}
  - {t: 15.0, mode: omni}
