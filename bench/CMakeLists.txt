# Google Benchmark programs; `cmake -DWRFT_BUILD_BENCH=ON` builds them.
add_executable(core_bench core_bench.cc)
target_link_libraries(core_bench PRIVATE wrft_core benchmark::benchmark benchmark::benchmark_main)
