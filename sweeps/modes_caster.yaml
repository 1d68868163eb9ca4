# Caster mode (issue 12): scenarios/caster_roll.yaml (sit, 2.1 m/s, 90 deg turn, stop, rise)
# over seeds and ground friction. docs/modes.md "Hold rates": held = no fall and both
# transitions complete (scripts/mode_sweep_table.py). ~9 runs, --jobs 1.
scenario: scenarios/caster_roll.yaml
seeds: [1, 3]
vary:
  - {key: ground.friction, values: [0.5, 0.75, 1.0]}
