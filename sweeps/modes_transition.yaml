# The quasi-static omni <-> dynamic transition (issue 12): scenarios/mode_omni_dynamic.yaml over
# the request's timing (0.6 s: the estimator has just settled; 2 s), ground friction and seeds.
# Held = no fall and both transitions complete (scripts/mode_sweep_table.py).
scenario: scenarios/mode_omni_dynamic.yaml
seeds: [1, 2]
vary:
  - {key: "commands[1].t", values: [0.6, 1.0, 2.0]}
  - {key: ground.friction, values: [0.5, 1.0]}
