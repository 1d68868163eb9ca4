alphred_module(core SOURCES check.cc json_writer.cc so3.cc yaml_reader.cc DEPS Eigen3::Eigen yaml-cpp)
