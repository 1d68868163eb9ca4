# The hold rate of the belly pick-up (issue 13, scenarios/pick_box4.yaml) at 1 kg, the heaviest
# box 4 the belly lift takes onto the back (docs/manipulation.md "The lift": at 2 kg and more the
# tip check sets the box down): the box's yaw -10, -5, 0 and +5 deg about the pose the pads need
# (+10 deg is refused before contact, more than the 10 deg tolerance with the body's own 0.3),
# its friction 0.5 and 1.0, seed 1: 8 runs. Held = the pick `ok`, the box latched on the
# back, upright, no fall: `/usr/bin/python3 scripts/manip_sweep_table.py out/sweeps/manip_pick_box4_hold`.
# Not in CI (8 runs of 60 s simulated, ~5 min on two cores).
scenario: scenarios/pick_box4.yaml
seeds: [1, 1]
vary:
  - key: packages[0].mass_kg
    values: [1.0]
  - key: packages[0].yaw_deg
    values: [34.7, 39.7, 44.7, 49.7]
  - key: packages[0].friction
    values: [0.5, 1.0]
out: out/sweeps/manip_pick_box4_hold
