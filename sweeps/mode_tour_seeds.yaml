# The mode tour (scenarios/mode_tour.yaml, the README's first command) over seeds: the EKF's
# robustness on the main job (docs/performance.md "mode_tour's sensitivity"). Per run the
# estimator's final and max position error, final yaw error, NEES and swing phases:
#   /usr/bin/python3 scripts/mode_tour_estimator_table.py out/sweeps/mode_tour_seeds
# 6 runs, ~1 min each here. docs/estimation.md "Slipping feet" has the table (447fe24, the gate).
scenario: scenarios/mode_tour.yaml
seeds: [1, 6]
