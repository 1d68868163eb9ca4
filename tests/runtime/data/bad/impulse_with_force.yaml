robot: alphred2
disturbances:
  - {t: 1.0, type: impulse, force: [0, 50, 0]}
