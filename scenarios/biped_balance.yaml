# Issue 12 item 4 (D 2.1, D 5.1): from omni's stance into the biped stance on the two winged
# feet (the wings down make each a 24.5 cm bar), 30 s and more of balance with the two free
# limbs moving through their workspace, a lateral and a forward push of 0.3 m/s during it,
# and back to omni's stance; no fall, the CoM inside the support polygon throughout
# (summary.json transitions[].min_support_margin_m > 0). The mode's own figures: docs/modes.md.
# Needs the mode machine's `commands[].mode` (issue 12 item 2).
name: biped_balance
robot: alphred2
duration_s: 66.0
seed: 1
mode: omni
estimator: ekf
commands:
  - {t: 0.0, vx: 0.0, vy: 0.0, yaw_rate: 0.0}
  - {t: 1.0, mode: biped}       # entry: wings down, two quasi-static steps, free limbs up (~13 s)
  - {t: 50.0, mode: omni}       # exit after > 30 s of balance (~12 s back to omni's stance)
disturbances:
  - {t: 24.0, type: impulse, delta_v: [0.0, 0.3, 0.0]}   # lateral (the start's heading: yaw 0)
  - {t: 36.0, type: impulse, delta_v: [0.3, 0.0, 0.0]}   # forward
