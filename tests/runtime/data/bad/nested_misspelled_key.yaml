robot: alphred2
mpc: {horizn: 10}
