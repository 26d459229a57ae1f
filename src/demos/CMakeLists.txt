# Synthetic human-like demonstrations (and later the learning evaluation): where planning and
# learning meet (DESIGN.md: they never include each other). Every *.cpp of this folder.
file(GLOB demos_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
stratagem_module(demos
  SOURCES ${demos_sources}
  PUBLIC_DEPS stratagem::planning stratagem::learning stratagem::robot stratagem::strategy
              stratagem::core
  PRIVATE_DEPS stratagem::validation fmt::fmt nlohmann_json::nlohmann_json)
