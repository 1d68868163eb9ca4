# The HAL types and RobotInterface; the sensor and camera configs' readers.
alphred_module(hal SOURCES sensor_config.cc depth_camera_config.cc DEPS alphred::core)
