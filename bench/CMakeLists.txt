# Google Benchmark programs; `cmake -DWRFT_BUILD_BENCH=ON` builds them.
add_executable(core_bench core_bench.cc)
target_link_libraries(core_bench PRIVATE wrft_core benchmark::benchmark benchmark::benchmark_main)

add_executable(scoring_bench scoring_bench.cc synthetic_scene.cc)
target_include_directories(scoring_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(scoring_bench PRIVATE wrft_scoring benchmark::benchmark
                      benchmark::benchmark_main)

add_executable(world_bench world_bench.cc)
target_include_directories(world_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(world_bench PRIVATE wrft_harness wrft_scenarios benchmark::benchmark
                      benchmark::benchmark_main)

add_executable(render_bench render_bench.cc)
target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(render_bench PRIVATE wrft_harness wrft_render wrft_scenarios
                      benchmark::benchmark benchmark::benchmark_main)

add_executable(model_bench model_bench.cc)
target_include_directories(model_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(model_bench PRIVATE wrft_model wrft_render benchmark::benchmark
                      benchmark::benchmark_main)
