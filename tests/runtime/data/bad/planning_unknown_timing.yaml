robot: alphred2
planning: {timing: wall}
