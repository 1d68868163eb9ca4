alphred_module(sim SOURCES arena.cc contact_switch.cc depth_camera.cc ir_range_sensor.cc mujoco_errors.cc package.cc mujoco_robot.cc plant_variation.cc terrain.cc disturbance.cc
               DEPS alphred::model alphred::hal mujoco::mujoco)
