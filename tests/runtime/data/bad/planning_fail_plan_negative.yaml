robot: alphred2
planning: {fail_plan: -2}
