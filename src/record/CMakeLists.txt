# MCAP logs (issue 16): the file writer, its CRC and the JSON / JSON Schema text of messages.
# zstd compression of chunks when Debian's libzstd (libzstd-dev) is found; without it chunks
# are stored uncompressed, which every MCAP reader accepts.
alphred_module(record SOURCES crc32.cc mcap_records.cc mcap_writer.cc json_text.cc foxglove_schemas.cc plan_file.cc
               DEPS alphred::core)
option(ALPHRED_ZSTD "Compress MCAP chunks with libzstd when it is found" ON)
if(ALPHRED_ZSTD)
  pkg_check_modules(ZSTD QUIET IMPORTED_TARGET libzstd)
endif()
if(ALPHRED_ZSTD AND ZSTD_FOUND)
  target_link_libraries(alphred_record PRIVATE PkgConfig::ZSTD)
  target_compile_definitions(alphred_record PRIVATE ALPHRED_HAVE_ZSTD=1)
  message(STATUS "record: MCAP chunks compressed with zstd ${ZSTD_VERSION}")
else()
  message(STATUS "record: no libzstd (or ALPHRED_ZSTD=OFF), MCAP chunks are written uncompressed")
endif()
