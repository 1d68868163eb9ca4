robot: alphred2
sensors: {contact_touchdown_delay_s: -0.01}
