robot: alphred2
contact_estimator: kalman
