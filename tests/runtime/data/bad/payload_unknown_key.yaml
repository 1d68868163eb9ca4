robot: alphred2
payload: {mass_kg: 1, size: [0.1, 0.1, 0.1]}
