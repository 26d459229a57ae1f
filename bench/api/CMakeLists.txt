stratagem_bench(api_bench SOURCES api_bench.cpp LIBS stratagem::api)
