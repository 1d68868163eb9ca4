robot: alphred2
commands:
  - {t: 0.5, vx: 0.2}
