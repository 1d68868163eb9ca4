robot: alphred2
planning: {latency: 0.1}
