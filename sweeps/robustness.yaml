# The robustness campaign (issue 16 item 3; the results are docs/robustness.md). One command
# runs it and rewrites the document:
#   /usr/bin/python3 scripts/robustness_campaign.py --jobs 2
# Each base scenario is run against each of its axes, one axis at a time (not their product):
# a base is a scenario of scenarios/ with `set:` keys replaced, every one on the EKF; an axis is
# the `vary:` and `seeds:` of an ordinary sweep (docs/sweeps.md). Every part is an `alphred
# sweep` of its own under OUT/parts/<base>__<axis>/, resumable like any sweep.
out: out/robustness

# The table's goals (issue 16): 100 % inside D's envelope, >= 95 % over the whole table.
envelope:
  push: {max_speed_mps: 0.7}
  friction: {min: 0.4}
  blocks: {max_height_m: 0.04}

bases:
  - name: mpc_trot_0.4
    scenario: scenarios/mpc_trot.yaml
    set:
      duration_s: 8.0
      commands: [{t: 0.0, vx: 0.0}, {t: 1.0, vx: 0.4}]
  - name: mpc_trot_1.0
    scenario: scenarios/mpc_trot.yaml
    set:
      duration_s: 8.0
      commands: [{t: 0.0, vx: 0.0}, {t: 1.0, vx: 0.5}, {t: 1.5, vx: 1.0}]
  - name: pd_trot_0.4
    scenario: scenarios/pd_trot_turn.yaml
    set:
      duration_s: 8.0
      commands: [{t: 0.0, vx: 0.0}, {t: 1.0, vx: 0.4}]
  - name: pd_trot_1.0
    scenario: scenarios/pd_trot_turn.yaml
    set:
      duration_s: 8.0
      commands: [{t: 0.0, vx: 0.0}, {t: 1.0, vx: 0.5}, {t: 1.5, vx: 1.0}]
  - name: zmp_cinder_block
    scenario: scenarios/zmp_cinder_block.yaml
    skip: [blocks]        # its terrain is the block it climbs
  - name: nlp_obstacle
    scenario: scenarios/nlp_obstacle.yaml
    skip: [blocks]

axes:
  # 8 directions x 4 strengths, each at 3 random times over one 0.5 s gait cycle (a random
  # gait phase). The base gets a zero impulse at 4 s for the sweep to change.
  - name: push
    base_set:
      disturbances: [{t: 4.0, type: impulse, delta_v: [0.0, 0.0, 0.0]}]
    seeds: [1, 1]
    vary:
      - key: disturbances[0].delta_v
        values:
          - [0.3, 0, 0]
          - [0.2121, 0.2121, 0]
          - [0, 0.3, 0]
          - [-0.2121, 0.2121, 0]
          - [-0.3, 0, 0]
          - [-0.2121, -0.2121, 0]
          - [0, -0.3, 0]
          - [0.2121, -0.2121, 0]
          - [0.5, 0, 0]
          - [0.3536, 0.3536, 0]
          - [0, 0.5, 0]
          - [-0.3536, 0.3536, 0]
          - [-0.5, 0, 0]
          - [-0.3536, -0.3536, 0]
          - [0, -0.5, 0]
          - [0.3536, -0.3536, 0]
          - [0.7, 0, 0]
          - [0.495, 0.495, 0]
          - [0, 0.7, 0]
          - [-0.495, 0.495, 0]
          - [-0.7, 0, 0]
          - [-0.495, -0.495, 0]
          - [0, -0.7, 0]
          - [0.495, -0.495, 0]
          - [1, 0, 0]
          - [0.7071, 0.7071, 0]
          - [0, 1, 0]
          - [-0.7071, 0.7071, 0]
          - [-1, 0, 0]
          - [-0.7071, -0.7071, 0]
          - [0, -1, 0]
          - [0.7071, -0.7071, 0]
      - {key: "disturbances[0].t", random: [4.0, 4.5], draws: 3, seed: 11}
  - name: friction
    seeds: [1, 5]
    vary:
      - {key: ground.friction, range: [0.3, 1.0], steps: 8}
  - name: payload             # unmodelled: the controller keeps the nominal mass
    seeds: [1, 5]
    vary:
      - {key: payload.mass_kg, range: [0.0, 3.0], steps: 4}
  - name: latency             # the state estimator's sensor stream late by this much (docs/scenarios.md)
    seeds: [1, 5]
    vary:
      - {key: sensors.latency_s, values: [0.0, 0.005, 0.01, 0.02]}
  - name: stiffness           # today's contact (0.005 s) to MuJoCo's default (0.02 s)
    seeds: [1, 5]
    vary:
      - {key: ground.contact_time_constant_s, values: [0.005, 0.01, 0.015, 0.02]}
  - name: strength
    seeds: [1, 5]
    vary:
      - {key: actuator_strength, values: [0.85, 1.0, 1.15]}
  - name: blocks              # random blocks on the path, a new layout per seed
    seeds: [1, 5]
    seed_keys: ["terrain[0].seed"]
    base_set:
      terrain: [{type: random_blocks, min: [0.8, -1.0], max: [6.0, 1.0], size: 0.2, height: [0.02, 0.03], seed: 1}]
    vary:
      - key: terrain[0].height
        values: [[0.02, 0.03], [0.03, 0.04], [0.04, 0.05], [0.05, 0.06]]
