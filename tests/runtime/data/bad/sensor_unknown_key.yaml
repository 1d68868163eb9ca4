robot: alphred2
sensors: {imu_nosie: false}
