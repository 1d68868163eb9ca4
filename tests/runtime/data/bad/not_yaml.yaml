robot: alphred2
duration_s: [1.0, 2.0
mode: {omni
