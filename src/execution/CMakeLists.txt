# Execution in MuJoCo (DESIGN.md `execution`): the simulated world written from our own models,
# the executor walking the strategy graph. MuJoCo appears in this module only.
find_package(mujoco REQUIRED)
file(GLOB execution_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
stratagem_module(execution
  SOURCES ${execution_sources}
  PUBLIC_DEPS stratagem::planning stratagem::constraints stratagem::robot stratagem::strategy
              stratagem::core
  PRIVATE_DEPS mujoco::mujoco fmt::fmt nlohmann_json::nlohmann_json)
