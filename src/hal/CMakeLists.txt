# Header-only interface: the HAL types and RobotInterface.
add_library(alphred_hal INTERFACE)
add_library(alphred::hal ALIAS alphred_hal)
target_include_directories(alphred_hal INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(alphred_hal INTERFACE alphred::core)
