stratagem_module(strategy
  SOURCES strategy_graph.cpp graph_algorithms.cpp strategy_io.cpp strategy_writer.cpp hierarchy.cpp
          node_splitting.cpp decomposition.cpp temporal_mapping.cpp dot_export.cpp
  PUBLIC_DEPS stratagem::core stratagem::temporal
  PRIVATE_DEPS stratagem::yaml_io)
