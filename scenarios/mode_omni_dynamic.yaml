# The omni <-> dynamic transition (D 2.1) on its own, on the EKF: from omni's broad stance
# into the dynamic stance one foot at a time (the CoM inside the other three feet's triangle
# with a margin), a trot there, and back to omni. Acceptance (issue 12): both transitions
# complete, min_support_margin_m > 0 for each, no fall.
name: mode_omni_dynamic
robot: alphred2
duration_s: 24.0
seed: 1
mode: omni
gait: {name: trot, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0, gait: stand}
  - {t: 1.0, mode: dynamic}
  - {t: 9.0, gait: trot, vx: 0.4}
  - {t: 13.0, vx: 0.0}
  - {t: 14.0, mode: omni}
