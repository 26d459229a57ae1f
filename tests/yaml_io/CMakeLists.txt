stratagem_test(yaml_io_tests SOURCES yaml_reader_test.cpp yaml_writer_test.cpp LIBS stratagem::yaml_io)
