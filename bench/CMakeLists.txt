# Google Benchmark micro-benchmarks of the stages.
add_executable(rsph_bench bench_stages.cpp)
target_link_libraries(rsph_bench PRIVATE rsph_engine benchmark::benchmark rsph_warnings)
