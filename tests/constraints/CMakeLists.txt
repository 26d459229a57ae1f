# Regions as pure geometry.
stratagem_test(constraints_tests
  SOURCES region_test.cpp box_region_test.cpp angle_box_region_test.cpp sphere_region_test.cpp
          cylinder_region_test.cpp cone_region_test.cpp direction_cone_region_test.cpp
          region_margin_test.cpp
          geometry_test.cpp frame_change_test.cpp region_properties.cpp ${STRATAGEM_ALLOCATION_COUNTER}
  LIBS stratagem::constraints)
# geometry_test.cpp checks the module's internal geometry helpers directly.
target_include_directories(constraints_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/constraints)
# Constraints on the robots and scenes of data/: evaluation, projection, constrained sampling.
stratagem_test(constraints_robot_tests
  SOURCES constrained_object_test.cpp region_spec_test.cpp domain_constraint_test.cpp
          constraint_set_test.cpp projection_test.cpp newton_projector_test.cpp
          rgd_projector_test.cpp constrained_sample_test.cpp ${STRATAGEM_ALLOCATION_COUNTER}
  LIBS stratagem::constraints)
