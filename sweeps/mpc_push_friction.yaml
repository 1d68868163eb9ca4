# An example sweep (docs/sweeps.md): the MPC trot in place of scenarios/mpc_push.yaml, its
# first push at three strengths, on three ground frictions, four seeds each: 36 runs.
#   build/alphred sweep sweeps/mpc_push_friction.yaml --jobs 2
scenario: scenarios/mpc_push.yaml
seeds: [1, 4]
vary:
  - {key: ground.friction, values: [0.3, 0.6, 1.0]}
  - key: disturbances[0].delta_v
    values: [[0.0, 0.7, 0.0], [0.0, 1.4, 0.0], [0.0, 2.1, 0.0]]
out: out/sweeps/mpc_push_friction
