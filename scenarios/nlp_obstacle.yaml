# D 3.5: the CoM + footstep NLP with vision (planner: nlp) trots 1 m on flat ground, then onto
# and over a 0.04 m obstacle, 0.25 m steps (0.6 s gait period at 0.417 m/s) and 0.6 s step
# time. The footholds come from the vision footstep adjuster on the elevation map of the depth
# camera (docs/perception.md); each plan's first step per foot is free in the NLP, weighted
# by the adjuster's alpha, the second pinned (D 3.4). Checked by
# tests/scenarios/planner_scenarios_test.cc: no fall, no stance foot on an edge, >= 8 plans
# stitched.
name: nlp_obstacle
robot: alphred2
duration_s: 9.0
seed: 1
mode: dynamic
gait: {name: trot, stance_s: 0.3, swing_s: 0.3}
controller: mpc
mpc: {horizon: 10, dt_s: 0.03, form: direct, swing_dynamics: true, rate_hz: 250}
planner: nlp
planning: {timing: fixed, latency_s: 0.05}
terrain:
  - {type: box, pos: [1.65, 0.0, 0.02], size: [0.5, 1.2, 0.04]}
camera: {}
commands:
  - {t: 0.0, vx: 0.0}
  - {t: 0.8, vx: 0.417}
