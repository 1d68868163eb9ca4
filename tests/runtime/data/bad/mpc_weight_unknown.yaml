robot: alphred2
mpc: {weights: {roll: 1}}
