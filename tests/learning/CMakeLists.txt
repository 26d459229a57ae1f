# Learning: every *_test.cpp of this folder in one executable. Region-fit tests check their
# regions with the constraints module's evaluator.
file(GLOB learning_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
stratagem_test(learning_tests
  SOURCES ${learning_test_sources} ${STRATAGEM_TEMP_DIR}
  LIBS stratagem::learning stratagem::constraints)
