robot: alphred2
mpc: {horizon: 21}
