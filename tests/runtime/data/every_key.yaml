# Every key the loader accepts, each at a value other than its default, so a key read into
# the wrong field shows. The robot is given as a path relative to this file's folder.
name: every_key
robot: ../../../robots/alphred2_heavy_feet
duration_s: 12.5
seed: 42
start: lying
ground: {friction: 0.6, contact_time_constant_s: 0.008, contact_damping_ratio: 0.9}
terrain:
  - {type: slope, x: -1.0, angle_deg: 10, length_m: 1.5}
mode: tripod
gait: {name: flying_trot, stance_s: 0.2, swing_s: 0.3}
controller: pd
mpc: {horizon: 20, dt_s: 0.02, form: indirect, swing_dynamics: false, rate_hz: 300,
      weights: {theta: [2, 3, 4], position: [5, 6, 7], omega: [0.1, 0.2, 0.3], velocity: [0.4, 0.5, 0.6], force: 2e-6}}
pd: {mode: position, rate_hz: 500}
planner: nlp
planning: {timing: measured, latency_s: 0.12, fail_plan: 3, restart_after_stop: false}
estimator: ukf
contact_estimator: switch
sensors:
  imu_noise: false
  gyro_noise_radps: 0.01
  accel_noise_mps2: 0.1
  gyro_bias_walk_radps: 1e-4
  accel_bias_walk_mps2: 1e-3
  gyro_bias_init_radps: 0.005
  accel_bias_init_mps2: 0.05
  encoder_quantization: false
  encoder_resolution_rad: 0.001
  contact_threshold_n: 12.5
  contact_delay_s: 0.0
  contact_touchdown_delay_s: 0.012
  contact_false_swing_fraction: 0.25
  contact_false_pulse_s: 0.03
  contact_false_pulse_start_s: [0.05, 0.15]
camera:
  enabled: true
  width_px: 120
  height_px: 60
  hfov_deg: 70
  vfov_deg: 40
  rate_hz: 15
  min_depth_m: 0.3
  max_depth_m: 3.0
  noise: false
  noise_frac_at_2m: 0.03
  quantization_m: 0.002
  pos_B_m: [0.15, 0.01, 0.02]
  pitch_deg: 35
commands:
  - {t: 0, vx: 0.1, vy: 0.2, yaw_rate: 0.3}
  - {t: 1.5, vx: 0.4}
  - {t: 3, yaw_rate: -0.5}
disturbances:
  - {t: 9.0, type: push, force: [10, 20, 30], duration_s: 0.25}
  - {t: 2.0, type: impulse, delta_v: [0.1, 0.2, 0.3]}
estimator_rate_hz: 500
planner_rate_hz: 350
log_rate_hz: 100
payload: {mass_kg: 2.5, offset: [0.05, -0.02, 0.1]}
actuator_strength: 0.9
