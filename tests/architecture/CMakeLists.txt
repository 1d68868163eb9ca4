alphred_test(architecture_test SOURCES module_deps_test.cc DEPS)
target_compile_definitions(architecture_test PRIVATE ALPHRED_BINARY_DIR="${PROJECT_BINARY_DIR}")
