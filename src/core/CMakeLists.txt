alphred_module(core SOURCES atomic_file.cc check.cc json.cc so3.cc yaml_reader.cc yaml_values.cc
               DEPS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
