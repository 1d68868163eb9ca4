alphred_test(teleop_frame_test SOURCES teleop_frame_test.cc DEPS alphred::teleop)
alphred_test(frame_parser_test SOURCES frame_parser_test.cc DEPS alphred::teleop)
alphred_test(teleop_safety_test SOURCES teleop_safety_test.cc DEPS alphred::teleop)
alphred_test(teleop_server_fuzz_test SOURCES teleop_server_fuzz_test.cc DEPS alphred::teleop)
alphred_test(operator_input_test SOURCES operator_input_test.cc DEPS alphred::teleop)
# End to end, against the wall clock (issue 14 acceptance): serve driven by the keyboard client
# in tmux, and by the gamepad client reading js_event records from a FIFO.
find_program(TMUX tmux)
if(TMUX)
  add_test(NAME teleop_keyboard_tmux
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/teleop_keyboard_tmux_test.py $<TARGET_FILE:alphred>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/keyboard_tmux)
  set_tests_properties(teleop_keyboard_tmux PROPERTIES TIMEOUT 400)
  # The same with the estimator, the MPC and the controller in their own processes.
  add_test(NAME teleop_keyboard_tmux_processes
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/teleop_keyboard_tmux_test.py $<TARGET_FILE:alphred>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/keyboard_tmux_processes --processes)
  set_tests_properties(teleop_keyboard_tmux_processes PROPERTIES TIMEOUT 400)
  # The keyboard client SIGKILLed mid-trot: the robot's command is zero within 0.5 s.
  add_test(NAME teleop_client_killed
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/teleop_client_killed_test.py $<TARGET_FILE:alphred>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/client_killed)
  set_tests_properties(teleop_client_killed PROPERTIES TIMEOUT 400)
  # `stall process: teleop`: the server's process SIGSTOPped 1.5 s mid-trot: zero command within 0.5 s.
  add_test(NAME teleop_server_stalled
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/teleop_server_stalled_test.py $<TARGET_FILE:alphred>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/server_stalled)
  set_tests_properties(teleop_server_stalled PROPERTIES TIMEOUT 400)
endif()
add_test(NAME teleop_gamepad_fifo
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/teleop_gamepad_fifo_test.py $<TARGET_FILE:alphred>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gamepad_fifo)
set_tests_properties(teleop_gamepad_fifo PROPERTIES TIMEOUT 400)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(teleop_alloc_test SOURCES teleop_alloc_test.cc DEPS alphred::teleop)
# Issue 14 item 5: teleop faults in lockstep (the client killed, its frames dropped).
alphred_test(fault_teleop_test SOURCES fault_teleop_test.cc DEPS alphred::teleop)
# Issue 14 item 6: `alphred view` under Xvfb, the robot found in xwd screenshots (skipped, with
# the reason printed, only when no display can start).
if(TARGET alphred_render_viewer)
  add_test(NAME viewer_xvfb
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer_xvfb_test.py $<TARGET_FILE:alphred>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/viewer_xvfb)
  set_tests_properties(viewer_xvfb PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
