# The biped shelf pick of box 4 (issue 13, scenarios/biped_shelf_pick.yaml) over the box's yaw
# (+-5 deg about its 45), its friction (0.5, 1.0) and its place (x +-2 cm: at 45 deg, out and
# across the heading at once, the box still resting on the shelf's corner). Held = the pick
# refused before contact, the box where it was (within 2 mm), no fall:
# scripts/biped_shelf_sweep_table.py, docs/manipulation.md "The biped shelf pick".
scenario: scenarios/biped_shelf_pick.yaml
seeds: [1, 2]
vary:
  - key: packages[0].yaw_deg
    values: [40.0, 45.0, 50.0]
  - key: packages[0].friction
    values: [0.5, 1.0]
  - key: packages[0].pos[0]
    values: [0.503259, 0.523259, 0.543259]
out: out/sweeps/biped_shelf_pick
