robot: alphred2
seed: 1.5
