robot: alphred2
disturbances:
  - {t: 1.0, type: push, force: [0, 50, 0], duration_s: 0}
