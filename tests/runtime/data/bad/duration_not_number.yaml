robot: alphred2
duration_s: abc
