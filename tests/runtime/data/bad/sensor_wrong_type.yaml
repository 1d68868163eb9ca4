robot: alphred2
sensors: {imu_noise: maybe}
