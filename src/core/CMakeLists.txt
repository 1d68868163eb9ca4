alphred_module(core SOURCES check.cc json_writer.cc yaml_reader.cc DEPS Eigen3::Eigen yaml-cpp)
