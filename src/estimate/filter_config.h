// Noise figures and settings of the leg-kinematics / IMU filters (EKF and UKF). The IMU
// figures come from the sensor description (hal::SensorConfig); the rest are the filter's own
// and are documented in docs/estimation.md.
#pragma once

#include "hal/sensor_config.h"

namespace alphred::estimate {

struct FilterConfig {
  // IMU white noise, std per reading (hal::SensorConfig: BMI088 class at 1 kHz). The filter
  // integrates the mean of the readings at both ends of its interval and takes this as the
  // noise of that mean (consecutive means share a reading).
  double accel_noise_mps2 = 0.03;
  double gyro_noise_radps = 0.003;
  // What the readings at the interval ends miss of the motion in between: the 1 kHz readings
  // between two 400 Hz ticks are not seen, and a foot impact lasts a few ms at tens of m/s^2
  // (and the simulator's `impulse` disturbance changes the velocity with no acceleration at
  // all). Extra white noise on the interval's input, std. Tuned on mpc_trot and mpc_push: from
  // 0.3 to 4 m/s^2 the closed loop improves (tracking RMSE 0.044 -> 0.034 m/s, NEES 23 -> 8)
  // as velocity leans more on the legs; beyond, the velocity estimate gets noisier.
  double accel_motion_noise_mps2 = 4.0;
  double gyro_motion_noise_radps = 0.05;
  // Bias random walks, std per reading at imu_rate_hz (hal::SensorConfig), and the initial
  // bias std (hal::SensorConfig *_bias_init_*).
  double accel_bias_walk_mps2 = 2e-4;
  double gyro_bias_walk_radps = 2e-5;
  double imu_rate_hz = 1000.0;
  double accel_bias_init_mps2 = 0.02;
  double gyro_bias_init_radps = 0.002;
  // Foot in contact: random walk for small slips and rolling of the foot sphere, m/sqrt(s).
  double foot_stance_walk_m_per_sqrt_s = 0.01;
  // Foot not in contact: inflated so the foot floats and does not pull the body.
  double foot_swing_walk_m_per_sqrt_s = 10.0;
  // The foot sphere's centre rolls on the ground with the tibia (leg_imu_model.h); off for
  // point feet.
  bool foot_rolling = true;
  // Leg kinematics reading s_i (D (2.7)), std per axis, m: encoder quantization (14 bit,
  // ~1e-4 rad uniform, times ~0.6 m of leg: 7e-5 m) is far below what the model misses (the
  // contact point rolls on the 2 cm foot sphere, link flex), so the figure is the latter's.
  // Divided by sqrt(p) for a contact probability p in [0.5, 1].
  double kinematics_noise_m = 0.003;
  // Flat ground: the feet in contact stand on the plane z = ground_z_m (their centres
  // foot_radius above it), measured with this std (soft contact and model error; the sphere
  // sinks a few mm under load). It bounds the height drift that leg kinematics alone leaves
  // (absolute position is unobservable) and matches the locomotion controller, which plans
  // footholds on z = 0. Off on terrain that is not a plane.
  bool flat_ground = true;
  // The height of the ground the feet start on (a platform's top; 0 on the plane): the
  // filter's initial height is measured from it. The flat plane's height when flat_ground.
  double ground_z_m = 0.0;
  double ground_height_noise_m = 0.005;
  // A foot counts as in contact for p >= this.
  double contact_threshold = 0.5;
  // Lying still (EstimatorInput::body_still): the yaw rate the body may still have (the pads'
  // reactions turn it on its casters), std; the zero-rate update's variance is this squared
  // plus the gyro's white noise squared. Leg kinematics alone pin the yaw-rate bias loosely
  // (the feet's stance walk lets a slow turn pass), so lying still 50 s let the yaw drift ~0.1
  // rad (docs/estimation.md "Lying still").
  double still_yaw_rate_radps = 0.01;
  bool still_update = true;   // off: EstimatorInput::body_still is ignored
  // The zero-rate update's innovation gate: a gyro z reading farther than this many standard
  // deviations (sqrt(P_bz + var)) from the bias is a real turn, not the bias, and is not taken
  // (with 0.01 rad/s the gate is 0.031 rad/s). Without it, mode_tour's settling turn after the
  // sit (-0.067 rad/s on the truth, 102 s) went into the bias, and the heading took -0.056 rad
  // in 0.5 s (docs/estimation.md "Lying still").
  double still_gate_sigma = 3.0;
  // Parked on the casters (EstimatorInput::body_parked): the body's velocity is measured as zero
  // with this std per axis (world). With no foot on the ground during a lift nothing else bounds
  // it: deliver_box4 at seed 2 drifted 3.2 m in 5 s (35-40 s) on the accelerometer's bias alone.
  // Taken with still_update (the scenario's estimator_still_update).
  double parked_velocity_mps = 0.02;
  // Slip gate: a foot taken as in contact (held since the previous tick) whose reading moves
  // over the ground (FootSlipVelocityW, horizontal) farther than slip_gate_sigma standard
  // deviations of sqrt(P_v + slip_speed_noise^2) per axis is sliding: this tick it is neither
  // measured nor held (its walk is the swing's), and it is re-seeded when it holds again. Unless
  // every held foot gates: then the body's velocity estimate is what is off (an impulse). The
  // noise covers the encoders' rate (J(q) qd) and the stance foot's rocking on its sphere.
  // 0 turns it off, the default. At 3 on 03adb0a (est13; the biped's exit, which had failed
  // with it, fixed by biped12) it removes mode_tour's heading steps (a 5 cm slide of foot 1 at
  // the biped's entry, 64.45 s; two feet at 0.2 m/s at its exit, 90 s), the final yaw error over
  // seeds 1-6 going from -0.25..+0.07 to -0.12..+0.02 rad, the same four runs holding; but
  // pd_slope (the PD trot up 15 degrees) then falls at 7.8 s, so it stays off
  // (docs/estimation.md "Slipping feet", "Held feet read the turn").
  double slip_gate_sigma = 0.0;
  double slip_speed_noise_mps = 0.03;
  // Held feet read the body's turn (leg_imu_model.h FeetPairYawRate, LegImuFilter::
  // FeetYawRateUpdate): two feet held since the previous tick whose readings are still in the
  // body (each |s_dot| under feet_still_speed_mps: the body stands on them, not walking over
  // them) and at least feet_yaw_rate_min_span_m apart across the vertical say the yaw rate the
  // gyro should read, so the gyro's reading less it measures the yaw-rate bias; the widest such
  // pair, once per tick, h = (w - b_w) . m_B, variance gyro_noise^2 |m_B|^2 + this noise^2 (the
  // feet's rocking on their spheres, soft contact). Without it only the feet's positions observe
  // the bias, and their stance walk lets it pass as a turn for ~200 s: mode_tour's biped balance
  // turned at -2.4 to -2.9 mrad/s on still feet (docs/estimation.md "Held feet read the turn").
  // The innovation gate (this many sigma) leaves out a pair that turns against the gyro: a foot
  // sliding, or rocking, which the "holds" of the measurement does not describe.
  bool feet_yaw_rate_update = true;
  double feet_yaw_rate_noise_radps = 0.01;
  double feet_still_speed_mps = 0.1;
  double feet_yaw_rate_min_span_m = 0.2;
  double feet_yaw_rate_gate_sigma = 3.0;
  // Initial position std (the start is at the world origin x-y, height from the feet), m,
  // initial yaw std (the simulator starts at yaw 0), rad, and initial velocity std (the robot
  // starts at rest), m/s.
  double init_position_m = 0.005;
  double init_yaw_rad = 0.005;
  double init_velocity_mps = 0.02;
};

// The defaults above with the IMU figures taken from the sensor description. A simulated IMU
// without noise still gets the nominal figures: a filter told its sensor is perfect diverges
// on the first model error.
inline FilterConfig MakeFilterConfig(const hal::SensorConfig& s) {
  FilterConfig c;
  if (s.imu_noise) {
    c.accel_noise_mps2 = s.accel_noise_mps2;
    c.gyro_noise_radps = s.gyro_noise_radps;
    c.accel_bias_walk_mps2 = s.accel_bias_walk_mps2;
    c.gyro_bias_walk_radps = s.gyro_bias_walk_radps;
    c.accel_bias_init_mps2 = s.accel_bias_init_mps2;
    c.gyro_bias_init_radps = s.gyro_bias_init_radps;
  }
  return c;
}

}  // namespace alphred::estimate
