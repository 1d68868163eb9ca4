# The biped's exit to omni on the EKF after a short balance (issue 13, docs/modes.md "Biped"):
# omni -> biped (~13 s), 6 s of balance, biped -> omni (~14 s). On 447fe24 this exit failed with
# "a stepping foot found no ground" (so did every request 6-36 s into the balance, with or
# without biped_shelf_pick.yaml's shelf and box; with ground truth it completed): the exit's
# first step shifted the CoM until the hind bar stood 1.1 cm from its hip-yaw axis, where the
# estimate's drift across the leg's plane turned into a radian of hip yaw (the bar twisted and
# slid 7 cm, the EKF's heading jumped 0.11 rad), and the stepping foot was mapped into the body
# through the level reference though the body stood tilted 0.02 rad on three feet. Now the shift
# stops 6 cm short of the hip-yaw axis and a foot in the air is placed through the estimated
# pose. tests/scenarios/biped_exit_ekf_test checks the exit completes and the robot stands;
# sweeps/biped_exit_ekf.yaml and biped_shelf_exit_ekf.yaml measure the family.
name: biped_exit_ekf
robot: alphred2
duration_s: 36.0
seed: 1
mode: omni
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, mode: biped}       # entry: wings down, two quasi-static steps, free limbs up (~13 s)
  - {t: 20.0, mode: omni}       # exit 6 s into the balance (~14 s back to omni's stance)
