stratagem_test(experiments_tests
  SOURCES suite_test.cpp bench_runner_test.cpp bench_report_test.cpp ${STRATAGEM_TEMP_DIR}
  LIBS stratagem::experiments nlohmann_json::nlohmann_json)
