# Biped mode (issue 12): scenarios/biped_balance.yaml (omni -> biped, 36 s of balance with the
# free limbs moving, two 0.3 m/s impulses, -> omni) over seeds and the first push's
# direction. Held = no fall and both transitions complete (scripts/mode_sweep_table.py).
scenario: scenarios/biped_balance.yaml
seeds: [1, 2]
vary:
  - key: disturbances[0].delta_v
    values: [[0.0, 0.3, 0.0], [0.0, -0.3, 0.0], [0.3, 0.0, 0.0], [-0.3, 0.0, 0.0]]
