robot: alphred2
ground: {contact_time_constant_s: 0}
