# The slip watch of the belly pick-up (issue 13, scenarios/pick_box4.yaml; task/slip_detector.h):
# box 4 at 0.1, 1 and 5 kg, friction 0.2 and 0.6 (against everything it touches, the pads too),
# turned -5, 0 and +5 deg about the pose the pads need; seed 1: 18 runs. The lift grips with
# 0.95 of the auto-clamp's flex force, ~15 N a pad: 2 mu F holds the weight with 0.1 kg at both
# frictions and 1 kg at 0.6, not 1 kg at 0.2 nor 5 kg. A trip where the grip holds is a false
# alarm, none where it cannot a missed slip (docs/manipulation.md "The slip cases"):
# `/usr/bin/python3 scripts/manip_sweep_table.py out/sweeps/manip_pick_box4_slip`.
# Not in CI (18 runs of 60 s simulated, ~7 min on one core).
scenario: scenarios/pick_box4.yaml
seeds: [1, 1]
vary:
  - key: packages[0].mass_kg
    values: [0.1, 1.0, 5.0]
  - key: packages[0].friction
    values: [0.2, 0.6]
  - key: packages[0].yaw_deg
    values: [39.7, 44.7, 49.7]
out: out/sweeps/manip_pick_box4_slip
