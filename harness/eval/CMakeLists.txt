# harness/eval/: the episode loop, policies, per-window scoring glue, results tables, reports,
# video and frame images.
add_library(wrft_harness_eval episode.cc policy.cc plan_blend.cc plan_forward.cc plan_lead_stop.cc tracker_inverse.cc report.cc results.cc frame_images.cc
            image_probe.cc shard.cc version.cc compare.cc closed_loop_score.cc rig_layout.cc
            ${WRFT_GIT_REVISION_CC})
add_dependencies(wrft_harness_eval wrft_git_revision)
target_compile_definitions(wrft_harness_eval PRIVATE
                           WRFT_MODEL_WEIGHTS_DIR="${PROJECT_SOURCE_DIR}/model/weights"
                           WRFT_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(wrft_harness_eval PUBLIC wrft_harness_sim wrft_core wrft_scoring wrft_render
                      wrft_scenarios wrft_model
                      PRIVATE ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
