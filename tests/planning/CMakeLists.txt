# Planning: every test that plans runs its result through the independent validator.
file(GLOB planning_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
stratagem_test(planning_tests
  SOURCES ${planning_test_sources} ${STRATAGEM_ALLOCATION_COUNTER}
  LIBS stratagem::planning stratagem::validation)
