# Micro-benchmarks with Google Benchmark (figures, not pass/fail tests).
find_package(benchmark REQUIRED)
add_executable(lancer_micro_bench micro_bench.cpp)
target_link_libraries(lancer_micro_bench PRIVATE lancer_core benchmark::benchmark)
