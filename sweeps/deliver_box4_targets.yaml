# The delivery of box 4 (issue 13, scenarios/deliver_box4.yaml: pick, stand, trot carry_to, lie
# down, drop) to other targets: the point 3 m straight ahead of the start and three more in other
# directions and at other distances, seeds 1-3. Each run's summary.json tasks[2].truth.rest_miss_m is
# where the box came to rest against the target on the truth; held = the pick, the carry and the
# drop `ok`, the box upright on the ground within 10 cm of the target, no fall:
# `/usr/bin/python3 scripts/deliver_sweep_table.py out/sweeps/deliver_box4_targets`.
# Not in CI (12 runs of 128 s simulated with the MPC trotting).
scenario: scenarios/deliver_box4.yaml
seeds: [1, 3]
vary:
  - key: tasks[1].pos
    values: [[3.0, 0.0], [2.0, 1.0], [2.0, -1.5], [1.5, 2.0]]
out: out/sweeps/deliver_box4_targets
