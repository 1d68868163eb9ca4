# The belly scan and auto-clamp of box 4 (issue 13, scenarios/pick_box4.yaml) over the box's
# yaw (+-10 deg about the pose the pads need) and seeds. Held = no fall (the sweep's own
# table); each run's summary.json tasks[0] says whether the scan and the clamp succeeded
# (status and reason, estimate vs truth): docs/manipulation.md "Variations".
scenario: scenarios/pick_box4.yaml
seeds: [1, 2]
vary:
  - key: packages[0].yaw_deg
    values: [34.7, 44.7, 54.7]
out: out/sweeps/manip_pick_box4
