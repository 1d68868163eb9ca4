robot: alphred2
gait: {name: gallop, stance_s: 0.2, swing_s: 0.2}
