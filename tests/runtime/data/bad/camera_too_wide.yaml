robot: alphred2
camera: {width_px: 640}
