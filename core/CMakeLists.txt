add_library(wrft_core
  agent_box.cc atomic_file.cc camera_rig.cc fnv1a.cc heap_tuning.cc map.cc polygon2.cc pose2.cc rigid3.cc sumo_angle.cc
  trajectory.cc)
target_include_directories(wrft_core PUBLIC ${PROJECT_SOURCE_DIR})
add_library(wrft::core ALIAS wrft_core)
