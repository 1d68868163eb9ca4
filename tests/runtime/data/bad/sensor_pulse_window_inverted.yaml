robot: alphred2
sensors: {contact_false_pulse_start_s: [0.2, 0.1]}
