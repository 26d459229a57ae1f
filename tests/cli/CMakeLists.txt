# Every *_test.cpp of this folder, run against the built executable.
file(GLOB cli_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
stratagem_test(cli_tests
  SOURCES ${cli_test_sources} ${STRATAGEM_TEMP_DIR}
  LIBS stratagem::core stratagem::learning nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE STRATAGEM_EXE="$<TARGET_FILE:stratagem>")
add_dependencies(cli_tests stratagem)
