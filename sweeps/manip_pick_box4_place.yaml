# The belly scan and auto-clamp of box 4 (issue 13, scenarios/pick_box4.yaml) over the box's
# friction and its X position (+-3 cm; the box sits at 45 deg, so this moves it both out and
# across the heading) and seeds. Held = no fall (the sweep's own table); each run's
# summary.json tasks[0] says whether the scan and the clamp succeeded:
# docs/manipulation.md "Variations".
scenario: scenarios/pick_box4.yaml
seeds: [1, 2]
vary:
  - key: packages[0].friction
    values: [0.5, 1.0]
  - key: packages[0].pos[0]
    values: [0.4152, 0.4452, 0.4752]
out: out/sweeps/manip_pick_box4_place
