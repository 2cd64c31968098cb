# Google Benchmark programs (preset "bench"). Numbers go in bench/README.md with
# the machine they came from.
add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE dexrot::claims dexrot::io benchmark::benchmark_main)

# The exact robust-rotation decision (StepGraph + survive, SPEC 2d) against n.
add_executable(robust_bench robust_bench.cpp)
target_link_libraries(robust_bench PRIVATE dexrot::core benchmark::benchmark_main)

# Every op of the oracle's hot path on mpq, cpp_rational, SmallRational, CGAL
# Epeck and double, plus the oracle end to end (bench/README.md, "Speed").
add_executable(side_by_side side_by_side.cpp)
target_link_libraries(side_by_side PRIVATE dexrot::io CGAL::CGAL PkgConfig::DEXROT_MPFR PkgConfig::DEXROT_GMP
                      benchmark::benchmark_main)
