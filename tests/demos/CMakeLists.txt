# Demos: every *_test.cpp of this folder in one executable. Generated demonstrations are checked
# with the independent validator.
file(GLOB demos_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
stratagem_test(demos_tests
  SOURCES ${demos_test_sources} ${STRATAGEM_TEMP_DIR}
  LIBS stratagem::demos stratagem::validation)
