robot: alphred2
terrain:
  - {type: box, pos: [1, 0, 0.1]}
