# The biped's exit to omni on the EKF (scenarios/biped_exit_ekf.yaml) requested at t = 6-50 s (the
# balance starts at ~14 s: a request during the entry is taken when it is done) x seeds 1-3.
# Held = no fall and the biped -> omni transition ok: scripts/biped_exit_sweep_table.py,
# docs/modes.md "The exit on the EKF".
scenario: scenarios/biped_exit_ekf.yaml
seeds: [1, 3]
vary:
  - key: duration_s
    values: [66.0]
  - key: commands[2].t
    values: [6.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0]
out: out/sweeps/biped_exit_ekf
