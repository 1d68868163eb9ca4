# D Table 5.1 box 8 on robots/alphred2_inward_pads (pads' faces 15 cm inward), the one box that
# robot lifts onto the back in scenarios/table_5_1_alphred2_inward_pads/ (docs/manipulation.md
# "D Table 5.1 run through the belly pick-up"): how far it holds over seeds and friction.
# Held = the pick `ok`, the box latched on the back, upright, no fall:
# `/usr/bin/python3 scripts/manip_sweep_table.py out/sweeps/manip_table_5_1_inward_box8`.
# Not in CI (6 runs of 60 s simulated).
scenario: scenarios/table_5_1_alphred2_inward_pads/box8.yaml
seeds: [1, 3]
vary:
  - key: packages[0].friction
    values: [0.5, 1.0]
out: out/sweeps/manip_table_5_1_inward_box8
