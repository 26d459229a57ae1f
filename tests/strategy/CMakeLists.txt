stratagem_test(strategy_tests
  SOURCES strategy_graph_test.cpp strategy_io_test.cpp strategy_writer_test.cpp hierarchy_test.cpp
          node_splitting_test.cpp decomposition_test.cpp temporal_mapping_test.cpp
          dot_export_test.cpp ${STRATAGEM_TEMP_DIR}
  LIBS stratagem::strategy)
