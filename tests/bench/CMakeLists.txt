# Google Benchmark microbenchmarks (Debian: libbenchmark-dev); not part of ctest.
find_package(benchmark REQUIRED)

add_executable(bench_learn bench_learn.cpp)
target_link_libraries(bench_learn PRIVATE heed_learn benchmark::benchmark heed_warnings)

add_executable(bench_translate bench_translate.cpp)
target_link_libraries(bench_translate PRIVATE heed_grammar benchmark::benchmark heed_warnings)

add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE heed_learn benchmark::benchmark heed_warnings)

# The DP side of the MiniZinc + Gecode check of the exact optimum (tests/bench/minizinc_peer.py).
add_executable(optimum_peer optimum_peer.cpp)
target_link_libraries(optimum_peer PRIVATE heed_core heed_warnings)
