# sweeps/manip_pick_box4_approach.yaml's family with box 4 at 0.1 kg (the pick's lightest acceptance
# mass), seed 1: 24 runs. `/usr/bin/python3 scripts/manip_sweep_table.py out/sweeps/manip_pick_box4_approach_light`.
# Not in CI (24 runs of 80 s simulated).
scenario: scenarios/pick_box4_approach.yaml
seeds: [1, 1]
vary:
  - key: packages[0].mass_kg
    values: [0.1]
  - key: packages[0].yaw_deg
    values: [29.7, 44.7, 59.7]
  - key: packages[0].pos
    values: [[0.4952, 0.4604, 0.07], [0.3952, 0.4604, 0.07], [0.4452, 0.5104, 0.07], [0.4452, 0.4104, 0.07]]
  - key: packages[0].friction
    values: [0.5, 1.0]
out: out/sweeps/manip_pick_box4_approach_light
