# Google Benchmark programs (preset "bench"). Numbers go in README.md with
# the machine they came from.
add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE dexrot::support dexrot::io benchmark::benchmark_main)
