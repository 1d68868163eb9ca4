robot: alphred2
start: sitting
