# Finds every system dependency of wrft. Each failure names the Debian package that provides it and
# the script that installs all of them, so a missing library is one clear message, not a link error.

set(WRFT_INSTALL_HINT "run: sudo scripts/install-deps.sh")

macro(wrft_require_package name debian_package)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "wrft: ${name} not found (Debian package ${debian_package}); ${WRFT_INSTALL_HINT}")
  endif()
endmacro()

find_package(PkgConfig QUIET)
if(NOT PkgConfig_FOUND)
  message(FATAL_ERROR "wrft: pkg-config not found (Debian package pkg-config); ${WRFT_INSTALL_HINT}")
endif()

macro(wrft_require_pkgconfig target module debian_package)
  pkg_check_modules(${target} QUIET IMPORTED_TARGET ${module})
  if(NOT ${target}_FOUND)
    message(FATAL_ERROR "wrft: pkg-config module ${module} not found (Debian package ${debian_package}); ${WRFT_INSTALL_HINT}")
  endif()
endmacro()

wrft_require_pkgconfig(EIGEN3 eigen3 libeigen3-dev)
wrft_require_pkgconfig(FCL fcl libfcl-dev)
wrft_require_pkgconfig(OSMESA osmesa libosmesa6-dev)
wrft_require_package(GEOS libgeos-dev CONFIG)
wrft_require_package(OpenCV libopencv-dev COMPONENTS core imgproc imgcodecs videoio)
wrft_require_package(yaml-cpp libyaml-cpp-dev)
wrft_require_package(nlohmann_json nlohmann-json3-dev)
wrft_require_package(CLI11 libcli11-dev CONFIG)
wrft_require_package(Threads libc6-dev)

# libsumo (embedded SUMO) is shipped by Debian's sumo package as libsumocpp without a CMake config.
find_path(SUMO_INCLUDE_DIR libsumo/libsumo.h)
find_library(SUMO_LIBRARY sumocpp)
if(NOT SUMO_INCLUDE_DIR OR NOT SUMO_LIBRARY)
  message(FATAL_ERROR "wrft: libsumo (libsumocpp.so, libsumo/libsumo.h) not found (Debian package sumo); ${WRFT_INSTALL_HINT}")
endif()
add_library(wrft::sumo UNKNOWN IMPORTED)
set_target_properties(wrft::sumo PROPERTIES IMPORTED_LOCATION ${SUMO_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${SUMO_INCLUDE_DIR})
# libtraci (the same API driving a sumo / sumo-gui process over TraCI; `--sumo-gui`), same package.
find_library(TRACI_LIBRARY tracicpp)
if(NOT TRACI_LIBRARY OR NOT EXISTS ${SUMO_INCLUDE_DIR}/libsumo/libtraci.h)
  message(FATAL_ERROR "wrft: libtraci (libtracicpp.so, libsumo/libtraci.h) not found (Debian package sumo); ${WRFT_INSTALL_HINT}")
endif()
add_library(wrft::traci UNKNOWN IMPORTED)
set_target_properties(wrft::traci PROPERTIES IMPORTED_LOCATION ${TRACI_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${SUMO_INCLUDE_DIR})
find_path(WRFT_SUMO_HOME data/xsd/net_file.xsd PATHS /usr/share/sumo NO_DEFAULT_PATH)
if(NOT WRFT_SUMO_HOME)
  message(FATAL_ERROR "wrft: SUMO data folder (/usr/share/sumo) not found (Debian package sumo); ${WRFT_INSTALL_HINT}")
endif()

# LibTorch from Debian's libtorch-dev. Its config adds flags we only want on model/ targets.
wrft_require_package(Torch libtorch-dev CONFIG)

if(WRFT_BUILD_TESTS)
  wrft_require_package(GTest libgtest-dev)
endif()
if(WRFT_BUILD_BENCH)
  wrft_require_package(benchmark libbenchmark-dev)
endif()
