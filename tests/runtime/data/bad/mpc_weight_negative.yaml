robot: alphred2
mpc: {weights: {theta: [1, -1, 1]}}
