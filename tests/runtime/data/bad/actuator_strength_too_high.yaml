robot: alphred2
actuator_strength: 2
