robot: alphred2
duration_s: 7200
