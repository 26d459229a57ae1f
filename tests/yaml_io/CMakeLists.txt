stratagem_test(yaml_io_tests SOURCES yaml_reader_test.cpp yaml_writer_test.cpp ${STRATAGEM_TEMP_DIR}
  LIBS stratagem::yaml_io)
