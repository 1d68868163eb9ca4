robot: alphred2
ground: {friction: 0}
