find_package(GTest REQUIRED)
include(GoogleTest)

# The heap-allocation counter of the allocation-free tests: add it to a test's SOURCES.
set(STRATAGEM_ALLOCATION_COUNTER ${CMAKE_CURRENT_SOURCE_DIR}/support/allocation_counter.cpp)
# AddressSanitizer owns malloc (the fuzz build, scripts/test.sh --sanitize): count through its
# allocation hook instead.
if(STRATAGEM_FUZZ OR CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  set(STRATAGEM_ALLOCATION_COUNTER
      ${CMAKE_CURRENT_SOURCE_DIR}/support/allocation_counter_sanitizer.cpp)
endif()
# Scratch directories for tests that write files: add it to a test's SOURCES.
set(STRATAGEM_TEMP_DIR ${CMAKE_CURRENT_SOURCE_DIR}/support/temp_dir.cpp)

# One test executable per module: stratagem_test(NAME SOURCES a_test.cpp ... LIBS stratagem::x ...)
function(stratagem_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE STRATAGEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  stratagem_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

add_subdirectory(core)
add_subdirectory(temporal)
add_subdirectory(yaml_io)
add_subdirectory(strategy)
add_subdirectory(robot)
add_subdirectory(constraints)
add_subdirectory(learning)
add_subdirectory(validation)
add_subdirectory(planning)
add_subdirectory(experiments)
add_subdirectory(demos)
add_subdirectory(execution)
add_subdirectory(viewer)
add_subdirectory(cli)
