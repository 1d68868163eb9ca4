alphred_module(perception SOURCES elevation_map.cc foothold_adjuster.cc
               DEPS alphred::model alphred::hal alphred::estimate)
