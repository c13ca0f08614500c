# harness/train/: data collection, imitation training, geometry pretraining and GRPO in the
# simulator (with torch: the only part of harness/ that includes it, in its .cc files only).
add_library(wrft_harness_train dataset.cc collect.cc curves.cc imitation.cc tensor_dataset.cc
            tick_sample.cc executed_samples.cc lead_label.cc collision_reward.cc offroad_reward.cc reverse_reward.cc progress_reward.cc pdms_reward.cc rft.cc rft_settings.cc state_pick.cc average.cc validation_rank.cc data_parallel.cc)
# c10d's Gloo process group (Debian's LibTorch is built with it; its header is guarded).
set_source_files_properties(data_parallel.cc PROPERTIES COMPILE_DEFINITIONS USE_C10D_GLOO)
target_link_libraries(wrft_harness_train PUBLIC wrft_harness_eval wrft_harness_sim wrft_model
                      PRIVATE PkgConfig::FCL ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
