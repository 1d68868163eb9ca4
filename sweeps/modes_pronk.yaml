# Pronk mode (issue 12): scenarios/pronk.yaml (omni -> pronk in place and at 0.5 m/s -> omni) over
# seeds and ground friction. Held = no fall and both transitions complete
# (scripts/mode_sweep_table.py).
scenario: scenarios/pronk.yaml
seeds: [1, 2]
vary:
  - {key: ground.friction, values: [0.5, 1.0]}
