# A run that starts in the biped mode (BipedMode::ActivateInMode): on the two winged feet with
# the free limbs up from the first cycle, 4 s of balance, then back to omni (the free feet down
# onto the ground, the stance feet stepped out, wings up). Checked by
# tests/behavior/biped_start_test.cc: no fall, the exit completes, omni's height after it.
name: mode_biped_start
robot: alphred2
duration_s: 20.0
seed: 1
mode: biped
controller: mpc
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 4.0, mode: omni}
