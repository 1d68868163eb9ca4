# Tripod mode (issue 12): scenarios/tripod_press.yaml (omni -> tripod, press on the wall, strike
# the board, -> omni) over press forces 30-60 N and ground friction. Held = no fall and both
# transitions complete; the tasks' own results are in each run's summary.json `tasks`
# (scripts/mode_sweep_table.py).
scenario: scenarios/tripod_press.yaml
vary:
  - {key: "tasks[0].force_n", values: [30, 45, 60]}
  - {key: ground.friction, values: [0.5, 1.0]}
