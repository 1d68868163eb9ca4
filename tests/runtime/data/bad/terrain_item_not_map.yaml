robot: alphred2
terrain:
  - box
