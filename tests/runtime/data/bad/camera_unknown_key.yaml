robot: alphred2
camera: {pitch_dg: 45}
