robot: alphred2
durration_s: 8.0
