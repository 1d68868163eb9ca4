robot: alphred2
gait: {name: trot, stance_s: 0, swing_s: 0.2}
