# Learning (DESIGN.md): demonstrations, segmentation, region fitting, strategy learning.
# Never depends on planning or validation.
file(GLOB learning_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
stratagem_module(learning
  SOURCES ${learning_sources}
  PUBLIC_DEPS stratagem::core stratagem::strategy stratagem::robot Eigen3::Eigen
  PRIVATE_DEPS stratagem::constraints stratagem::yaml_io nlohmann_json::nlohmann_json
               Boost::headers fmt::fmt)
