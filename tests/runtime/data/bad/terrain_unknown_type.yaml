robot: alphred2
terrain:
  - {type: box, pos: [1, 0, 0.1], size: [1, 1, 0.2]}
  - {type: hill, x: 2}
