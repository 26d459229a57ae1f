# The paper's experiments as a benchmark: a suite file, the runner (planner + independent
# validator, one run per thread) and its report. Meets planning and validation; no learning.
find_package(Threads REQUIRED)
stratagem_module(experiments
  SOURCES suite.cpp bench_runner.cpp bench_report.cpp
  PUBLIC_DEPS stratagem::planning stratagem::validation stratagem::strategy stratagem::robot
  PRIVATE_DEPS stratagem::yaml_io nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
