stratagem_module(validation
  SOURCES trajectory.cpp constraint_conversion.cpp validator.cpp
  PUBLIC_DEPS stratagem::strategy stratagem::constraints stratagem::robot nlohmann_json::nlohmann_json
)
