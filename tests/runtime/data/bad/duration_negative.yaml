robot: alphred2
duration_s: -2
