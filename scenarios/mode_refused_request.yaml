# A request that cannot be met leaves the robot in a safe state (issue 12's acceptance; docs/
# modes.md "Omni"). The foot switches here need 100 N to close, more than a foot of the
# standing robot carries (~43 N), so the biped's own precondition ("a foot is not on the
# ground") holds the request until it is refused 3 s later; then vx 2.1 m/s, a caster speed,
# reaches omni on the stand gait, whose stance cannot travel: omni holds still. Before the
# omni limit (behavior/omni_velocity_limit.h) the hub walked the body off its feet and fell
# 0.8 s after the command. Checked by tests/behavior/omni_refusal_test.cc.
name: mode_refused_request
robot: alphred2
duration_s: 9.0
seed: 1
mode: omni
gait: {name: stand, stance_s: 0.25, swing_s: 0.25}
controller: mpc
estimator: ekf
sensors: {contact_threshold_n: 100}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.5, mode: biped}
  - {t: 5.0, vx: 2.1}
