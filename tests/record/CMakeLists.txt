# The MCAP writer (src/record): CRC32 against known vectors, record layouts against
# hand-computed bytes, and whole files read back by the MCAP reference reader from npm.
alphred_test(record_test SOURCES crc32_test.cc mcap_records_test.cc json_text_test.cc DEPS alphred::record)
# The MCAP reference reader from npm on files of the writer and on `alphred run`'s run.mcap;
# runs the binary, so it gets its path as ALPHRED_BINARY (tests/app/app_test_util.h).
alphred_test(mcap_reader_test SOURCES mcap_writer_test.cc run_mcap_test.cc DEPS alphred::record alphred::runtime)
target_include_directories(mcap_reader_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(mcap_reader_test PRIVATE ALPHRED_BINARY="$<TARGET_FILE:alphred>")
add_dependencies(mcap_reader_test alphred)
