robot: alphred2
commands:
  - {t: 0}
  - {t: 1.0, vx: 0.2}
  - {t: 1.0, vx: 0.4}
