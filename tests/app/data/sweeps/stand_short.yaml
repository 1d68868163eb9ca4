# The sweep tests' base scenario: 0.2 s of stand (scenarios/stand.yaml), so that hundreds of
# runs take a minute on two cores; one impulse, for key paths into a list.
name: stand_short
robot: alphred2
duration_s: 0.2
seed: 1
start: lying
mode: omni
controller: stand
estimator: ekf
sensors: {imu_noise: true, contact_delay_s: 0.005}
commands:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
disturbances:
  - {t: 0.1, type: impulse, delta_v: [0.0, 0.0, 0.0]}
