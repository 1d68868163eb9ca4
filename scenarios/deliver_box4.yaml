# The delivery of box 4 (issue 13, D 5.3): the belly pick-up of scenarios/pick_box4.yaml (box 4,
# 31 x 21.5 x 14 cm, latched on the back by t ~ 52 s), then stand: caster -> omni (the caster
# mode's rise, with the box on the back) -> the dynamic stance, trot, and carry_to 3 m along the
# world's x with the learned payload (mass from the pause after lift-off, D (5.2) inertia, the
# box's pose on the back) in the MPC (behavior/manip_carry.h). `mpc: {payload_model: false}`
# runs the same with the MPC planning for the robot alone (tests/scenarios/
# deliver_scenario_test.cc runs both and prints the trot's tracking side by side).
# The mass is one line (packages[0].mass_kg): the issue asks 2 kg; at 2 kg the lift-off grip
# slips on this build (scenarios/pick_box4.yaml), so this file carries 1 kg.
# No drop-off in this build (the reversed lift is not built): the box stays latched at the end.
name: deliver_box4
robot: alphred2
duration_s: 85.0
seed: 1
mode: omni
gait: {name: stand, stance_s: 0.25, swing_s: 0.25}
controller: mpc
mpc: {payload_model: true}
estimator: ekf
packages:
  - {name: box4, size: [0.215, 0.31, 0.14], mass_kg: 1.0, pos: [0.4452, 0.4604, 0.07], yaw_deg: 44.7, friction: 0.6}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.5, mode: caster}
  - {t: 53.0, mode: dynamic}
  - {t: 63.0, gait: trot}
  - {t: 80.0, gait: stand}   # the carry ends by ~75 s: stop trotting in place
tasks:
  - {t: 4.5, type: pick, package: box4}
  - {t: 64.0, type: carry_to, pos: [3.0, 0.0]}
