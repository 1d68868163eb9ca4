find_package(Threads REQUIRED)
# Teleoperation (D 2.3, docs/teleop.md): the wire frame, the TCP server, the safety rules and
# the stack's command source fed by them.
alphred_module(teleop SOURCES teleop_frame.cc frame_parser.cc teleop_safety.cc teleop_server.cc operator_input.cc
                      teleop_client.cc
               DEPS alphred::ipc alphred::record alphred::runtime Threads::Threads)
