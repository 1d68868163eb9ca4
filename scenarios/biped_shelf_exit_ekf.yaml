# biped_shelf_pick.yaml (box 4 on the 1.02 m shelf, the pick refused before contact) with the
# biped's exit to omni afterwards, on the EKF: on 447fe24 it failed with "a stepping foot found
# no ground" (the faced foot came down 0.8 cm above its target, the body tilted 0.02 rad on three
# feet and the foot mapped through the level reference; docs/modes.md "Biped", "The exit on the
# EKF"). sweeps/biped_shelf_exit_ekf.yaml runs it over exit times and seeds.
name: biped_shelf_exit_ekf
robot: alphred2
duration_s: 36.0
seed: 1
mode: omni
estimator: ekf
terrain:
  - {type: box, pos: [0.738406, 0.738406, 0.51], size: [0.6, 0.6, 1.02]}     # the shelf: corner 0.62 m out
  - {type: box, pos: [0.85, -0.85, 0.0725], size: [0.4, 0.4, 0.145]}        # the platform, beside the right diagonal
packages:
  - {name: box4, size: [0.215, 0.31, 0.14], mass_kg: 1.5, pos: [0.523259, 0.523259, 1.09], yaw_deg: 45.0, friction: 0.6}
commands:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, mode: biped}       # entry: wings down, two quasi-static steps, free limbs up (~13 s)
  - {t: 20.0, mode: omni}       # exit after the refused pick (~14 s back to omni's stance)
tasks:
  - {t: 16.0, type: pick, package: box4}
