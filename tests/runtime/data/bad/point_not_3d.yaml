robot: alphred2
disturbances:
  - {t: 1.0, type: impulse, delta_v: [0, 1]}
