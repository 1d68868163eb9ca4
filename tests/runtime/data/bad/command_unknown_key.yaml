robot: alphred2
commands:
  - {t: 0, vz: 0.2}
