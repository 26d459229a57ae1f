cmake_minimum_required(VERSION 3.25)
project(stratagem VERSION 0.1.0 DESCRIPTION "Strategy graphs and TDCSP-RRT planning" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The module libraries are linked into the Python extension (a shared object) too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRATAGEM_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(STRATAGEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STRATAGEM_PYTHON "Build the Python module (pybind11, numpy)" ON)
option(STRATAGEM_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(STRATAGEM_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang; everything built with ASan+UBSan)" OFF)
if(STRATAGEM_FUZZ)
  include(fuzz/sanitizers.cmake)
endif()

# Warnings for every target of ours.
function(stratagem_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(STRATAGEM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# One library per module (DESIGN.md): the link graph enforces the module walls.
function(stratagem_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(stratagem_${name} ${ARG_SOURCES})
  add_library(stratagem::${name} ALIAS stratagem_${name})
  target_include_directories(stratagem_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(stratagem_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  stratagem_warnings(stratagem_${name})
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED)  # headers only: Boost.Math (Clopper–Pearson bounds)

include(GNUInstallDirs)
if(STRATAGEM_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(src/core)
add_subdirectory(src/temporal)
add_subdirectory(src/yaml_io)
add_subdirectory(src/strategy)
add_subdirectory(src/robot)
add_subdirectory(src/constraints)
add_subdirectory(src/learning)
add_subdirectory(src/validation)
add_subdirectory(src/planning)
add_subdirectory(src/experiments)
add_subdirectory(src/demos)
add_subdirectory(src/execution)
add_subdirectory(src/viewer)
add_subdirectory(src/api)
add_subdirectory(src/cli)
if(STRATAGEM_PYTHON)
  add_subdirectory(python)
endif()

# The shipped data, found relative to the binaries (api/data_directory.h): installed at
# PREFIX/share/stratagem/data, linked at BUILD/share/stratagem/data in the build tree.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/stratagem)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data ${PROJECT_BINARY_DIR}/share/stratagem/data SYMBOLIC)
# The viewer's script (viewer/web, from npm): bundled by esbuild into one file that `view` and
# `report` inline, found beside the binaries as the data is (api/data_directory.h).
option(STRATAGEM_VIEWER "Bundle the viewer's script (needs node and viewer/web/node_modules)" ON)
if(STRATAGEM_VIEWER)
  find_program(NODE_EXECUTABLE node)
  if(NOT NODE_EXECUTABLE OR NOT EXISTS ${PROJECT_SOURCE_DIR}/viewer/web/node_modules)
    message(FATAL_ERROR "The viewer needs node and viewer/web/node_modules: run "
                        "scripts/install-deps.sh (npm ci), or configure with -DSTRATAGEM_VIEWER=OFF")
  endif()
  file(GLOB viewer_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/viewer/web/src/*.js)
  set(STRATAGEM_VIEWER_SCRIPT ${PROJECT_BINARY_DIR}/share/stratagem/viewer/viewer.js)
  add_custom_command(OUTPUT ${STRATAGEM_VIEWER_SCRIPT}
    COMMAND ${NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/viewer/web/build.mjs ${STRATAGEM_VIEWER_SCRIPT}
    DEPENDS ${viewer_sources} ${PROJECT_SOURCE_DIR}/viewer/web/build.mjs
            ${PROJECT_SOURCE_DIR}/viewer/web/package-lock.json
    COMMENT "Bundling the viewer's script (esbuild)")
  add_custom_target(viewer_script ALL DEPENDS ${STRATAGEM_VIEWER_SCRIPT})
  install(FILES ${STRATAGEM_VIEWER_SCRIPT} DESTINATION ${CMAKE_INSTALL_DATADIR}/stratagem/viewer)
endif()
install(TARGETS stratagem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/stratagem/data)

if(STRATAGEM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(STRATAGEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(STRATAGEM_FUZZ)
  add_subdirectory(fuzz)
endif()
