# Determinism check (tests/app/determinism_test.cc): standing on random blocks, hit by an
# impulse and then pushed, with sensor noise on. Two runs must write the same log.csv.
name: disturbed_blocks
robot: alphred2
duration_s: 2.0
seed: 7
start: standing
mode: omni
controller: stand
estimator: ground_truth
sensors: {imu_noise: true, contact_delay_s: 0.005}
terrain:
  - {type: random_blocks, min: [-0.8, -0.8], max: [0.8, 0.8], size: 0.15, height: [0.005, 0.02], seed: 3}
commands:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
disturbances:
  - {t: 0.5, type: impulse, delta_v: [0.3, 0.0, 0.0]}
  - {t: 1.0, type: push, force: [0.0, -120.0, 0.0], duration_s: 0.1}
