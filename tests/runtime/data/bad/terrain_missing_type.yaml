robot: alphred2
terrain:
  - {x: 1.0, height: 0.1}
