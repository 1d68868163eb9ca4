# The approach sweep's family (sweeps/manip_pick_box4_approach.yaml) without the approach: the robot
# lies down where it stands and picks box 4 as it lies (scenarios/pick_box4.yaml): 1 kg, yaw -15, 0
# and +15 deg about the pose the pads need, 5 cm off in each of +-x and +-y, friction 0.5 and 1.0,
# seeds 1-2: 48 runs. `/usr/bin/python3 scripts/manip_sweep_table.py out/sweeps/manip_pick_box4_family_before`.
# Not in CI (48 runs of 60 s simulated).
scenario: scenarios/pick_box4.yaml
seeds: [1, 2]
vary:
  - key: packages[0].mass_kg
    values: [1.0]
  - key: packages[0].yaw_deg
    values: [29.7, 44.7, 59.7]
  - key: packages[0].pos
    values: [[0.4952, 0.4604, 0.07], [0.3952, 0.4604, 0.07], [0.4452, 0.5104, 0.07], [0.4452, 0.4104, 0.07]]
  - key: packages[0].friction
    values: [0.5, 1.0]
out: out/sweeps/manip_pick_box4_family_before
