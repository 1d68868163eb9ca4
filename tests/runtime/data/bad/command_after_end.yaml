robot: alphred2
duration_s: 2
commands:
  - {t: 0}
  - {t: 3, vx: 0.2}
