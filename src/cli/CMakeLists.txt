# The command-line face: thin, no logic of its own (DESIGN.md).
add_executable(stratagem main.cpp consistent_command.cpp dot_command.cpp robot_command.cpp
                         check_command.cpp plan_command.cpp bench_command.cpp
                         cli_output.cpp)
target_link_libraries(stratagem PRIVATE stratagem::strategy stratagem::temporal stratagem::robot stratagem::validation stratagem::planning stratagem::experiments CLI11::CLI11
                                        nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(stratagem PRIVATE STRATAGEM_VERSION="${PROJECT_VERSION}"
                                              STRATAGEM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
set_target_properties(stratagem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
stratagem_warnings(stratagem)
