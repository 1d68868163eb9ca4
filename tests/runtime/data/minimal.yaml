# Nothing but the robot: everything else takes scenario.h's defaults.
robot: alphred2
