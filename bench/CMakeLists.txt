find_package(benchmark REQUIRED)
add_executable(vj_bench bench_evaluator.cpp)
target_link_libraries(vj_bench PRIVATE vj_synth benchmark::benchmark)
