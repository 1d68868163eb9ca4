# Exit status 1 on a fall (tests/app/stand_acceptance_test.cc): standing, then thrown
# sideways and up far beyond what the joint PD can catch.
name: falls
robot: alphred2
duration_s: 3.0
seed: 1
start: standing
mode: omni
controller: stand
estimator: ground_truth
commands:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
disturbances:
  - {t: 0.5, type: impulse, delta_v: [0.0, 4.0, 3.0]}
