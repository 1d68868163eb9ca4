robot: alphred2
duration_s: 3
disturbances:
  - {t: 4.0, type: impulse, delta_v: [0, 1, 0]}
