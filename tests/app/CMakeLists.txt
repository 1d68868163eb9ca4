# End-to-end tests of the `alphred` binary (issue 2 acceptance): bad input through the
# command line, the standing scenario, determinism, video, plots and the sim benchmark. One
# binary; the tests that run the binary get its path as ALPHRED_BINARY.
alphred_test(app_test
  SOURCES cli_errors_test.cc stand_acceptance_test.cc determinism_test.cc video_test.cc
          plot_bench_test.cc report_test.cc simulation_failure_test.cc early_errors_test.cc interrupt_test.cc
  DEPS alphred::runtime yaml-cpp)
target_compile_definitions(app_test PRIVATE ALPHRED_BINARY="$<TARGET_FILE:alphred>")
add_dependencies(app_test alphred)

# cmake --install into a temporary prefix, then the installed binary runs a two-line scenario
# from / (issue 11 item 1).
add_test(NAME install_runs_from_root
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_COMMAND})

# `alphred sweep` (issue 16 item 2): the sweep file and its expansion, then the binary with the
# local executor (200 runs killed half-way and resumed) and with the Slurm executor against a
# single-node Slurm the test starts and stops itself.
alphred_test(sweep_test SOURCES sweep_spec_test.cc DEPS alphred::sweep alphred::runtime)
alphred_test(sweep_cli_test SOURCES sweep_cli_test.cc sweep_slurm_test.cc DEPS alphred::runtime nlohmann_json::nlohmann_json)
target_compile_definitions(sweep_cli_test PRIVATE ALPHRED_BINARY="$<TARGET_FILE:alphred>")
target_link_libraries(sweep_cli_test PRIVATE util)   # forkpty: the progress bar on a terminal
add_dependencies(sweep_cli_test alphred)

# The robustness campaign's script (issue 16 item 3) on a campaign of 10 short runs.
add_test(NAME robustness_campaign
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/robustness_campaign_test.py $<TARGET_FILE:alphred>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/robustness_campaign)
set_tests_properties(robustness_campaign PROPERTIES TIMEOUT 600)
