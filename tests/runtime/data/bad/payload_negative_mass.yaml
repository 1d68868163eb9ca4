robot: alphred2
payload: {mass_kg: -1}
