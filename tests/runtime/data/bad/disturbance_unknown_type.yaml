robot: alphred2
disturbances:
  - {t: 1.0, type: kick, delta_v: [0, 1, 0]}
