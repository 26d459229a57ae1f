# The pipelines every face shares (DESIGN.md `api`): plan -> shortcut -> time -> write, check,
# learn, demonstrations in a folder, execute, and where the shipped data is. Every *.cpp of this folder.
file(GLOB api_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
stratagem_module(api
  SOURCES ${api_sources}
  PUBLIC_DEPS stratagem::planning stratagem::validation stratagem::learning stratagem::demos
              stratagem::execution stratagem::viewer
              stratagem::robot stratagem::strategy stratagem::core
  PRIVATE_DEPS fmt::fmt nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
