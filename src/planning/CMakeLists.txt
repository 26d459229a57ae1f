# OMPL ships a CMake config without targets (lower-case package name, DESIGN.md); its
# pkg-config file would force -std=c++14, so CMake it is. Its OMPL_LIBRARIES also lists Boost
# development libraries Debian's libompl-dev does not pull in; libompl.so itself carries its
# Boost dependencies, so the first entry (OMPL proper) is all we link.
find_package(ompl REQUIRED)
list(GET OMPL_LIBRARIES 0 OMPL_CORE_LIBRARY)
file(GLOB planning_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
stratagem_module(planning
  SOURCES ${planning_sources}
  PUBLIC_DEPS stratagem::strategy stratagem::temporal stratagem::constraints stratagem::robot
  PRIVATE_DEPS nlohmann_json::nlohmann_json ${OMPL_CORE_LIBRARY})
target_include_directories(stratagem_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
