alphred_test(teleop_frame_test SOURCES teleop_frame_test.cc DEPS alphred::teleop)
alphred_test(frame_parser_test SOURCES frame_parser_test.cc DEPS alphred::teleop)
alphred_test(teleop_safety_test SOURCES teleop_safety_test.cc DEPS alphred::teleop)
alphred_test(teleop_server_fuzz_test SOURCES teleop_server_fuzz_test.cc DEPS alphred::teleop)
