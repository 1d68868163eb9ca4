robot: alphred2
terrain:
  - {type: slope, x: 1.0, angle_deg: -10}
