# The belly pick-up after the approach (issue 13, D 5.3 steps 1-2; scenarios/pick_box4_approach.yaml,
# behavior/manip_approach.h): box 4 at 1 kg placed off the pose the pads need, by -15, 0 and +15 deg
# of yaw and by 5 cm in each of +-x and +-y of the world, friction 0.5 and 1.0, seeds 1-2: 48 runs.
# The robot walks to the pose that faces the box, lies down and picks. Held = the pick `ok`, the box
# latched on the back, upright, no fall:
# `/usr/bin/python3 scripts/manip_sweep_table.py out/sweeps/manip_pick_box4_approach`.
# The same variations without the approach: sweeps/manip_pick_box4_family_before.yaml.
# Not in CI (48 runs of 80 s simulated, ~25 min on two cores).
scenario: scenarios/pick_box4_approach.yaml
seeds: [1, 2]
vary:
  - key: packages[0].mass_kg
    values: [1.0]
  - key: packages[0].yaw_deg
    values: [29.7, 44.7, 59.7]
  - key: packages[0].pos
    values: [[0.4952, 0.4604, 0.07], [0.3952, 0.4604, 0.07], [0.4452, 0.5104, 0.07], [0.4452, 0.4104, 0.07]]
  - key: packages[0].friction
    values: [0.5, 1.0]
out: out/sweeps/manip_pick_box4_approach
