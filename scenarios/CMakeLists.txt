# scenarios/: scenario, family and suite YAML, the shipped SUMO networks, and their loader.
add_library(wrft_scenarios scenario_loader.cc scenario_writer.cc)
target_link_libraries(wrft_scenarios PUBLIC wrft_core PRIVATE yaml-cpp)
target_compile_definitions(wrft_scenarios PRIVATE WRFT_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_library(wrft::scenarios ALIAS wrft_scenarios)
