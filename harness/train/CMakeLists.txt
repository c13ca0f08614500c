# harness/train/: data collection, imitation training, geometry pretraining and GRPO in the
# simulator (with torch: the only part of harness/ that includes it, in its .cc files only).
add_library(wrft_harness_train dataset.cc collect.cc curves.cc imitation.cc tensor_dataset.cc
            tick_sample.cc collision_reward.cc rft.cc)
target_link_libraries(wrft_harness_train PUBLIC wrft_harness_eval wrft_harness_sim wrft_model
                      PRIVATE PkgConfig::FCL ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
