robot: alphred2
sensors: {contact_false_swing_fraction: 1.5}
