# libFuzzer harnesses, one per input the project reads (built with STRATAGEM_FUZZ=ON and clang;
# fuzz/sanitizers.cmake instruments everything else). Run them with scripts/fuzz.sh.
set(STRATAGEM_FUZZERS)

# stratagem_fuzzer(NAME LIBS stratagem::x ...): NAME_fuzzer from NAME_fuzzer.cpp.
function(stratagem_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE ${ARG_LIBS})
  target_compile_definitions(${name}_fuzzer PRIVATE STRATAGEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  stratagem_warnings(${name}_fuzzer)
  set(STRATAGEM_FUZZERS ${STRATAGEM_FUZZERS} ${name}_fuzzer PARENT_SCOPE)
endfunction()

stratagem_fuzzer(strategy LIBS stratagem::strategy)
stratagem_fuzzer(scene LIBS stratagem::robot)
stratagem_fuzzer(robot_setup LIBS stratagem::robot)
stratagem_fuzzer(urdf LIBS stratagem::robot)
stratagem_fuzzer(trajectory LIBS stratagem::validation stratagem::robot)
stratagem_fuzzer(execution LIBS stratagem::viewer stratagem::robot)
stratagem_fuzzer(demonstration LIBS stratagem::learning)
stratagem_fuzzer(segmenter LIBS stratagem::learning)

# `ninja fuzzers` builds them all.
add_custom_target(fuzzers DEPENDS ${STRATAGEM_FUZZERS})
