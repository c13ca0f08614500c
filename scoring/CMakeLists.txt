# scoring/: PDMS, LQR tracker, PDM-Closed. Depends on core, Eigen, FCL and GEOS only.
add_library(wrft_scoring
  bicycle_model.cc centerline.cc comfort.cc geometry2.cc geometry_probe.cc lqr_tracker.cc
  map_index.cc map_polygons.cc path.cc pdm_closed.cc pdm_scorer.cc savgol.cc scene_json.cc
  scorer_config.cc trajectory_sim.cc epdms.cc)
target_link_libraries(wrft_scoring PUBLIC wrft_core
                      PRIVATE PkgConfig::EIGEN3 PkgConfig::FCL GEOS::geos_c nlohmann_json::nlohmann_json)
add_library(wrft::scoring ALIAS wrft_scoring)
