# Google Benchmark micro-benchmarks of the stages, and the scaling script (scaling.sh).
add_executable(rsph_bench bench_stages.cpp)
target_link_libraries(rsph_bench PRIVATE rsph_engine benchmark::benchmark rsph_warnings)
target_compile_definitions(rsph_bench PRIVATE RSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(RSPH_BUILD_TESTS)
  # Smoke runs so the benchmarks never rot: every micro-benchmark on the 10^4 boxes, a few
  # iterations each, and one `rsph bench` line.
  add_test(NAME bench_smoke COMMAND rsph_bench --benchmark_filter=side:22/|test:1
           --benchmark_min_time=0.01)
  add_test(NAME rsph_bench_command COMMAND rsph bench --n 2000 --steps 2 --scheme gsph2)
  set_tests_properties(rsph_bench_command PROPERTIES PASS_REGULAR_EXPRESSION "neighbour_interactions_per_second_per_core")
  add_test(NAME rsph_bench_pair_block COMMAND rsph bench --n 2000 --steps 2 --scheme rsph --pair-block 100)
  set_tests_properties(rsph_bench_pair_block PROPERTIES PASS_REGULAR_EXPRESSION "\"pair_block\":100,")
  add_test(NAME rsph_bench_kernel COMMAND rsph bench --n 2000 --steps 2 --scheme rsph --kernel wendland_c2)
  set_tests_properties(rsph_bench_kernel PROPERTIES PASS_REGULAR_EXPRESSION "\"h_factor\":1.1,\"kernel\":\"wendland_c2\"")
endif()
