stratagem_bench(planning_bench SOURCES planning_bench.cpp LIBS stratagem::planning)
