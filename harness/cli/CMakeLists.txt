# harness/cli/: one file per `wrft` verb, and main.cc.
add_library(wrft_harness_cli doctor.cc merge_command.cc regress_command.cc render_command.cc
            run_command.cc scenarios_command.cc score_command.cc import_osm_command.cc
            collect_command.cc train_command.cc)
target_link_libraries(wrft_harness_cli PUBLIC wrft_harness_train wrft_harness_eval wrft_harness_sim
                      PRIVATE wrft::sumo wrft::traci ${OpenCV_LIBS} nlohmann_json::nlohmann_json)

add_executable(wrft main.cc)
target_link_libraries(wrft PRIVATE wrft_harness_cli CLI11::CLI11)
set_target_properties(wrft PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
