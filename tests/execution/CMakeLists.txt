# Execution in MuJoCo: the simulated world, and short executions, one per kind of event.
file(GLOB execution_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
stratagem_test(execution_tests
  SOURCES ${execution_test_sources}
  LIBS stratagem::api stratagem::execution stratagem::validation)
