robot: alphred2
sensors: {gyro_noise_radps: -0.1}
