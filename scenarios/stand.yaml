# Default scenario: ALPHRED-2 lying on its belly casters stands up to the nominal omni
# stance (D 2.1) and holds it. Acceptance (issue 2): no fall; after 3 s the base is within
# 2 cm of its nominal height and roll and pitch are within 0.02 rad.
name: stand
robot: alphred2
duration_s: 5.0
seed: 1
start: lying
mode: omni
controller: stand
estimator: ekf
sensors: {imu_noise: true, contact_delay_s: 0.005}
commands:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
