robot: alphred2
terrain:
  - {type: random_blocks, min: [0, 1], max: [2, -1], size: 0.2, height: [0.02, 0.04]}
