robot: alphred2
controller: lqr
