stratagem_module(core
  SOURCES interval_union.cpp pose.cpp rng.cpp termination.cpp error.cpp quantity.cpp
          file_output.cpp
  PUBLIC_DEPS Eigen3::Eigen)
