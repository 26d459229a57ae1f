# The imported targets of src/robot are directory-scoped: find them here too.
find_package(urdfdom REQUIRED)
find_package(fcl REQUIRED)
find_library(OROCOS_KDL_LIB orocos-kdl REQUIRED)
# Kinematics, setup loading and IK (orocos-kdl is the test oracle only).
stratagem_test(robot_tests
  SOURCES robot_model_test.cpp kinematics_test.cpp ik_test.cpp ${STRATAGEM_ALLOCATION_COUNTER}
  LIBS stratagem::robot ${OROCOS_KDL_LIB} urdfdom::urdfdom_model)
# Scenes and collision checking.
stratagem_test(collision_tests
  SOURCES scene_test.cpp frames_test.cpp collision_test.cpp ${STRATAGEM_ALLOCATION_COUNTER}
          ${STRATAGEM_TEMP_DIR}
  LIBS stratagem::robot stratagem::yaml_io fcl)
