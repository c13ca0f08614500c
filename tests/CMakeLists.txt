# GoogleTest suites mirror the source tree (tests/core/*_test.cc for core/*.cc).
include(GoogleTest)

function(wrft_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

wrft_add_test(core_test
  SOURCES core/pose2_test.cc core/sumo_angle_test.cc core/trajectory_test.cc
          core/camera_rig_test.cc core/agent_box_test.cc
  LIBS wrft_core)

# The doctor proves every real dependency (libsumo, OSMesa, LibTorch, FCL, GEOS, OpenCV) works.
add_test(NAME wrft_doctor COMMAND wrft doctor)
set_tests_properties(wrft_doctor PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "all 6 checks passed")

wrft_add_test(scoring_test
  SOURCES scoring/scene_builder.cc scoring/pdm_scorer_test.cc
  LIBS wrft_scoring)
target_include_directories(scoring_test PRIVATE ${PROJECT_SOURCE_DIR})
