# Included by the top-level CMakeLists.txt when STRATAGEM_FUZZ=ON, before any target exists:
# every target of the project (libraries, tests, the CLI) is compiled with AddressSanitizer and
# UndefinedBehaviorSanitizer, and with libFuzzer's coverage instrumentation (fuzzer-no-link), so
# that the harnesses of fuzz/ see coverage inside the loaders. Needs clang.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STRATAGEM_FUZZ=ON needs clang: CC=clang CXX=clang++ cmake ...")
endif()
add_compile_options(-fsanitize=address,undefined -fsanitize=fuzzer-no-link
                    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
