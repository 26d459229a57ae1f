stratagem_module(yaml_io
  SOURCES yaml_reader.cpp yaml_writer.cpp
  PUBLIC_DEPS stratagem::core yaml-cpp)
