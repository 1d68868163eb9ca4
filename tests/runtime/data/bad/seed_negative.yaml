robot: alphred2
seed: -3
