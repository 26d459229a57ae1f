stratagem_test(cli_tests
  SOURCES cli_test.cpp consistent_cli_test.cpp dot_cli_test.cpp robot_cli_test.cpp check_cli_test.cpp plan_cli_test.cpp bench_cli_test.cpp ${STRATAGEM_TEMP_DIR}
  LIBS stratagem::core nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE STRATAGEM_EXE="$<TARGET_FILE:stratagem>")
add_dependencies(cli_tests stratagem)
