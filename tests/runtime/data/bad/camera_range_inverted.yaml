robot: alphred2
camera: {min_depth_m: 2.0, max_depth_m: 1.0}
