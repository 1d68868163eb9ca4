robot: ./no_such_robot
