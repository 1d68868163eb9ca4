robot: alphred2
payload: {mass_kg: 1, offset: [0, 3, 0]}
