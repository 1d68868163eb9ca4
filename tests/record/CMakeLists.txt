# The MCAP writer (src/record): CRC32 against known vectors, record layouts against
# hand-computed bytes, and whole files read back by the MCAP reference reader from npm.
alphred_test(record_test SOURCES crc32_test.cc mcap_records_test.cc json_text_test.cc DEPS alphred::record)
