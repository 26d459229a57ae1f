stratagem_test(core_tests
  SOURCES interval_union_test.cpp pose_test.cpp rng_test.cpp termination_test.cpp error_test.cpp
          quantity_test.cpp file_output_test.cpp file_input_test.cpp xml_text_test.cpp
          ${STRATAGEM_TEMP_DIR}
  LIBS stratagem::core)
