stratagem_module(core
  SOURCES interval_union.cpp pose.cpp rng.cpp termination.cpp error.cpp quantity.cpp
          file_output.cpp file_input.cpp xml_text.cpp
  PUBLIC_DEPS Eigen3::Eigen)
