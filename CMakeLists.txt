# wrft: closed-loop driving benchmark harness. One library per module (core <- scoring, render,
# scenarios <- model <- harness), the `wrft` executable, GoogleTest tests and Google Benchmarks.
cmake_minimum_required(VERSION 3.18)
project(wrft VERSION 0.1.0 LANGUAGES C CXX)

option(WRFT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WRFT_BUILD_BENCH "Build the Google Benchmark programs under bench/" OFF)
# e.g. -DWRFT_SANITIZE=address,undefined: every target compiled and linked with those sanitizers
# (docs/hostile-input.md says which tests run under them and what it costs).
set(WRFT_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: none)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(WRFT_CCACHE ccache)
if(WRFT_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER ${WRFT_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${WRFT_CCACHE})
endif()

include(cmake/WrftDependencies.cmake)
include(cmake/WrftGitRevision.cmake)

add_compile_options(-Wall -Wextra)
if(WRFT_SANITIZE)
  add_compile_options(-fsanitize=${WRFT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${WRFT_SANITIZE})
endif()

add_subdirectory(core)
add_subdirectory(scoring)
add_subdirectory(render)
add_subdirectory(scenarios)
add_subdirectory(model)
add_subdirectory(harness)
add_subdirectory(python)

if(WRFT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WRFT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
