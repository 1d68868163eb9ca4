# Caster mode (issue 12 item 3, D 2.1) on the EKF: from omni's stance the robot sits down onto
# its belly casters, pushes itself up to D's 2.1 m/s with its feet like a skateboarder and
# coasts, turns 90 deg on a yaw-rate command (0.5 rad/s for pi s), stops on a zero command
# and rises back to omni. Acceptance (issue 12): mean speed over 3 s >= 2.1 m/s; the turn;
# stopped within 2 m of the zero command; the rise completes; nothing but the casters and
# the feet touches the ground; the roll's cost of transport at most 0.21 of pd_trot_turn's
# (D: 0.55 against 2.6). Checked by tests/behavior/caster_mode_test.cc (the same sequence
# on MuJoCo + EKF) and tests/scenarios/caster_scenario_test.cc (this file through the mode
# machine).
name: caster_roll
robot: alphred2
duration_s: 24.0
seed: 1
mode: omni
gait: {name: stand, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.5, mode: caster}
  - {t: 4.0, vx: 2.1}
  - {t: 10.0, vx: 2.1, yaw_rate: 0.5}
  - {t: 13.1416, vx: 2.1, yaw_rate: 0.0}
  - {t: 14.5, vx: 0.0}
  - {t: 17.5, mode: omni}
