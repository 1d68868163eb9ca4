robot: alphred2
planner_rate_hz: 0
