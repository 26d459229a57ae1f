# The command-line face: thin, no logic of its own (DESIGN.md).
# Every *.cpp of this folder: a command is one file (commands.h, CommandRegistration).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(stratagem ${cli_sources})
target_link_libraries(stratagem PRIVATE stratagem::api stratagem::viewer stratagem::strategy stratagem::temporal stratagem::robot
                                        stratagem::validation stratagem::planning
                                        stratagem::experiments stratagem::learning stratagem::demos
                                        CLI11::CLI11
                                        nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(stratagem PRIVATE STRATAGEM_VERSION="${PROJECT_VERSION}")
set_target_properties(stratagem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
stratagem_warnings(stratagem)
