# harness/: orchestration (SUMO world, episode loop, suite runner, reports, CLI). Only module that
# touches libsumo.
add_library(wrft_harness agent_futures.cc doctor.cc episode.cc policy.cc report.cc results.cc run_command.cc route_follower.cc render_command.cc frame_images.cc image_probe.cc scenarios_command.cc score_command.cc sumo_home.cc
            sumo_map.cc sumo_gui_viewer.cc sumo_client_embedded.cc sumo_client_remote.cc
            sumo_probe.cc version.cc world.cc
            ${WRFT_GIT_REVISION_CC})
add_dependencies(wrft_harness wrft_git_revision)
target_compile_definitions(wrft_harness PRIVATE WRFT_SUMO_HOME="${WRFT_SUMO_HOME}"
                           WRFT_MODEL_WEIGHTS_DIR="${PROJECT_SOURCE_DIR}/model/weights"
                           WRFT_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(wrft_harness PUBLIC wrft_core wrft_scoring wrft_render wrft_scenarios wrft_model
                      PRIVATE wrft::sumo wrft::traci ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
# harness is the only module that touches libsumo; its tests reach SUMO's own answers directly.
add_library(wrft::harness ALIAS wrft_harness)

add_executable(wrft cli/main.cc)
target_link_libraries(wrft PRIVATE wrft_harness CLI11::CLI11)
set_target_properties(wrft PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
