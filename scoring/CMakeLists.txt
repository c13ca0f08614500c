# scoring/: PDMS, LQR tracker, PDM-Closed. Depends on core, Eigen, FCL and GEOS only.
add_library(wrft_scoring geometry_probe.cc)
target_link_libraries(wrft_scoring PUBLIC wrft_core PRIVATE PkgConfig::EIGEN3 PkgConfig::FCL GEOS::geos_c)
add_library(wrft::scoring ALIAS wrft_scoring)
