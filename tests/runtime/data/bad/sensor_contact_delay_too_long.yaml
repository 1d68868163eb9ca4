robot: alphred2
sensors: {contact_delay_s: 0.5}
