# Determinism check (tests/app/determinism_test.cc): omni into biped on the EKF, through the
# free limbs' unload and lift (the phase where a free limb's first target was read before it
# was written, and the log followed whatever the heap held).
name: biped_entry
robot: alphred2
duration_s: 12.6
seed: 1
mode: omni
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 1.0, mode: biped}
