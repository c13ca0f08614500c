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
          core/camera_rig_test.cc core/agent_box_test.cc core/atomic_file_test.cc core/fnv1a_test.cc
  LIBS wrft_core)

# The doctor proves every real dependency (libsumo, OSMesa, LibTorch and an optimised BLAS, FCL, GEOS, OpenCV) works.
add_test(NAME wrft_doctor COMMAND wrft doctor)
set_tests_properties(wrft_doctor PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "all 8 checks passed")

wrft_add_test(scoring_test
  SOURCES scoring/scene_builder.cc scoring/pdm_scorer_test.cc scoring/lqr_tracker_test.cc
          scoring/savgol_test.cc scoring/scene_json_test.cc scoring/velocity_fit_fixture_test.cc
          scoring/epdms_test.cc scoring/map_polygons_test.cc scoring/geometry2_test.cc
  LIBS wrft_scoring nlohmann_json::nlohmann_json)
target_include_directories(scoring_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(scoring_test PRIVATE
  WRFT_SCORE_FIXTURES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures/scoring")

# `wrft score` end to end on hand-written fixtures.
set(WRFT_SCORE_FIXTURES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/scoring)
add_test(NAME wrft_score_single
         COMMAND wrft score --scene ${WRFT_SCORE_FIXTURES}/two_lane_parked_car.scene.json
                 --trajectory ${WRFT_SCORE_FIXTURES}/straight_10mps.plan.json)
set_tests_properties(wrft_score_single PROPERTIES PASS_REGULAR_EXPRESSION
  "plan 0      NC 1.0000  DAC 1.0000  DDC 1.0000  TTC 1.0000  C 1.0000  EP 1.0000  PDMS 1.0000")
add_test(NAME wrft_score_batch
         COMMAND wrft score --scene ${WRFT_SCORE_FIXTURES}/two_lane_parked_car.scene.json
                 --trajectories ${WRFT_SCORE_FIXTURES}/batch.plans.jsonl)
set_tests_properties(wrft_score_batch PROPERTIES PASS_REGULAR_EXPRESSION
  "plan 1      invalid: pose 2 field y is not finite.*plan 3      NC 1.0000  DAC 0.0000")
# An OpenStreetMap extract (hand-written: a roundabout, a two-lane road whose speed limit changes,
# a signalised crossing) to a network and a random-route suite that SUMO runs; its zero-length
# connectors are skipped with a warning naming them.
add_test(NAME wrft_import_osm
         COMMAND ${CMAKE_COMMAND} -E env bash -c
           "rm -rf ${CMAKE_BINARY_DIR}/osm-import && $<TARGET_FILE:wrft> scenarios import-osm ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/osm/tiny.osm --out ${CMAKE_BINARY_DIR}/osm-import --count 4 2>&1 && $<TARGET_FILE:wrft> run --suite ${CMAKE_BINARY_DIR}/osm-import/tiny.suite.yaml --policy constant-velocity --limit 2 --out ${CMAKE_BINARY_DIR}/osm-import/run 2>&1")
set_tests_properties(wrft_import_osm PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION
  "lane ':1_[01]_0' has fewer than two distinct shape points.*4 scenarios checked and run, 0 problems.*mean PDMS [0-9.]+ over 2 scenario")

# A real OpenStreetMap extract that nobody here wrote: SUMO's own Spreewaldring (sumo-tools,
# which scripts/install-deps.sh installs) imports, every scenario checks and runs, and PDM-Closed
# drives three of them well (0.988 over all five when this test was written).
find_file(WRFT_SPREEWALD_OSM spreewaldring.osm
          PATHS /usr/share/sumo/tools/game/racing $ENV{SUMO_HOME}/tools/game/racing NO_DEFAULT_PATH)
if(WRFT_SPREEWALD_OSM)
  add_test(NAME wrft_import_osm_spreewaldring
           COMMAND ${CMAKE_COMMAND} -E env bash -c
             "rm -rf ${CMAKE_BINARY_DIR}/osm-spreewald && $<TARGET_FILE:wrft> scenarios import-osm ${WRFT_SPREEWALD_OSM} --out ${CMAKE_BINARY_DIR}/osm-spreewald --count 5 2>&1 && $<TARGET_FILE:wrft> run --suite ${CMAKE_BINARY_DIR}/osm-spreewald/spreewaldring.suite.yaml --policy pdm-closed --limit 3 --out ${CMAKE_BINARY_DIR}/osm-spreewald/run 2>&1")
  set_tests_properties(wrft_import_osm_spreewaldring PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION
    "5 scenarios checked and run, 0 problems.*mean PDMS (0[.][89][0-9]*|1[.]0*) over 3 scenario")
else()
  message(WARNING "sumo-tools' spreewaldring.osm not found: wrft_import_osm_spreewaldring is not run (scripts/install-deps.sh installs it)")
endif()

# Real OpenStreetMap extracts nobody here wrote, in the formats OSM is handed out in: osmnx's
# test extracts (python-osmnx-doc, which scripts/install-deps.sh installs): West Oakland as .osm.bz2
# (named in capitals here: suffixes match in any case; the unpacked XML is removed after use)
# and a German village's .osm turned into PBF here (osmium). Each imports, every scenario checks
# and runs, and PDM-Closed drives three of them (West Oakland 0.889, the village 0.700 when this
# test was written; the floor is 0.6).
find_file(WRFT_OAKLAND_OSM West-Oakland.osm.bz2
          PATHS /usr/share/doc/python-osmnx-doc/examples/tests/input_data NO_DEFAULT_PATH)
find_file(WRFT_VILLAGE_OSM "planet_10.068,48.135_10.071,48.137.osm"
          PATHS /usr/share/doc/python-osmnx-doc/examples/tests/input_data NO_DEFAULT_PATH)
find_program(WRFT_OSMIUM osmium)
if(WRFT_OAKLAND_OSM AND WRFT_VILLAGE_OSM AND WRFT_OSMIUM)
  add_test(NAME wrft_import_osm_compressed_real_extracts
           COMMAND ${CMAKE_COMMAND} -E env bash -c
             "D=${CMAKE_BINARY_DIR}/osm-real && rm -rf $D && mkdir -p $D && ${WRFT_OSMIUM} cat '${WRFT_VILLAGE_OSM}' -o $D/village.osm.pbf && cp ${WRFT_OAKLAND_OSM} $D/West-Oakland.OSM.BZ2 && $<TARGET_FILE:wrft> scenarios import-osm $D/West-Oakland.OSM.BZ2 --out $D/oakland --count 4 2>&1 && test ! -e $D/oakland/West-Oakland.unpacked.osm && echo unpacked-removed && $<TARGET_FILE:wrft> run --suite $D/oakland/West-Oakland.suite.yaml --policy pdm-closed --limit 3 --out $D/oakland/run 2>&1 && $<TARGET_FILE:wrft> scenarios import-osm $D/village.osm.pbf --out $D/village --count 4 2>&1 && $<TARGET_FILE:wrft> run --suite $D/village/village.suite.yaml --policy pdm-closed --limit 3 --out $D/village/run 2>&1")
  set_tests_properties(wrft_import_osm_compressed_real_extracts PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION
    "West-Oakland.suite.yaml [(]4 scenarios[)].*4 scenarios checked and run, 0 problems.*unpacked-removed.*mean PDMS (0[.][6-9][0-9]*|1[.]0*) over 3 scenario.*village.suite.yaml [(]4 scenarios[)].*4 scenarios checked and run, 0 problems.*mean PDMS (0[.][6-9][0-9]*|1[.]0*) over 3 scenario")
else()
  message(WARNING "python-osmnx-doc's OSM extracts or osmium not found: wrft_import_osm_compressed_real_extracts is not run (scripts/install-deps.sh installs them)")
endif()

# What is not a road network gets one error naming the file and netconvert's (or osmium's) own
# complaint: an empty file, XML cut off mid-way, bytes that are not PBF or not gzip, footways only.
add_test(NAME wrft_import_osm_bad_input
         COMMAND ${CMAKE_COMMAND} -E env bash -c
           "D=${CMAKE_BINARY_DIR}/osm-bad && rm -rf $D && mkdir -p $D && : > $D/empty.osm && head -c 600 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/osm/tiny.osm > $D/cut.osm && echo garbage > $D/bad.osm.pbf && echo garbage > $D/bad.net.xml.gz && sed 's/k=\\\"highway\\\" v=\\\"[a-z_]*\\\"/k=\\\"highway\\\" v=\\\"footway\\\"/' ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/osm/tiny.osm > $D/foot.osm && for f in empty.osm cut.osm bad.osm.pbf bad.net.xml.gz foot.osm; do $<TARGET_FILE:wrft> scenarios import-osm $D/$f --out $D/out-$f 2>&1; echo rc=$?; done")
set_tests_properties(wrft_import_osm_bad_input PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION
  "empty.osm: netconvert could not make a road network of it [(]Error: [^)]+[)].*rc=2.*cut.osm: netconvert could not make a road network of it [(]Error: [^)]+[)].*rc=2.*bad.osm.pbf: osmium could not read it as OpenStreetMap PBF.*rc=2.*bad.net.xml.gz: gzip could not read it as gzip [(]gzip: [^)]*not in gzip format[)].*rc=2.*foot.net.xml: no lane of this network allows cars.*rc=2")

# Two real-world SUMO networks that SUMO's authors converted from OpenStreetMap (sumo-tools), used
# as they are (`import-osm` of a .net.xml): Bologna's Pasubio area, whose edge ids hold brackets
# ("38[0]a", which the suite's YAML must quote; here under a file name with brackets, '#' and a
# space too), and the A10 near Berlin, whose ramps are slower than the ego's 8 m/s start (SUMO
# refused the departure; here gzipped, as SUMO networks are often handed out). Both failed before
# those fixes.
find_file(WRFT_PASUBIO_NET pasubio_buslanes.net.xml
          PATHS /usr/share/sumo/tools/sumolib/scenario/scenarios/RealWorld/pasubio
                $ENV{SUMO_HOME}/tools/sumolib/scenario/scenarios/RealWorld/pasubio NO_DEFAULT_PATH)
find_file(WRFT_A10KW_NET osm.net.xml
          PATHS /usr/share/sumo/tools/game/A10KW $ENV{SUMO_HOME}/tools/game/A10KW NO_DEFAULT_PATH)
if(WRFT_PASUBIO_NET AND WRFT_A10KW_NET)
  add_test(NAME wrft_import_real_sumo_networks
           COMMAND ${CMAKE_COMMAND} -E env bash -c
             "rm -rf ${CMAKE_BINARY_DIR}/net-import && mkdir -p ${CMAKE_BINARY_DIR}/net-import && cp ${WRFT_PASUBIO_NET} \"${CMAKE_BINARY_DIR}/net-import/pasubio [bus]#1.net.xml\" && $<TARGET_FILE:wrft> scenarios import-osm \"${CMAKE_BINARY_DIR}/net-import/pasubio [bus]#1.net.xml\" --out ${CMAKE_BINARY_DIR}/net-import/pasubio --count 8 2>&1 && gzip -c ${WRFT_A10KW_NET} > ${CMAKE_BINARY_DIR}/net-import/a10kw.net.xml.gz && $<TARGET_FILE:wrft> scenarios import-osm ${CMAKE_BINARY_DIR}/net-import/a10kw.net.xml.gz --out ${CMAKE_BINARY_DIR}/net-import/a10kw --count 8 2>&1")
  set_tests_properties(wrft_import_real_sumo_networks PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION
    "pasubio [[]bus[]]#1.suite.yaml [(]8 scenarios[)].*8 scenarios checked and run, 0 problems.*a10kw.suite.yaml [(]8 scenarios[)].*8 scenarios checked and run, 0 problems")
else()
  message(WARNING "sumo-tools' real-world networks not found: wrft_import_real_sumo_networks is not run")
endif()

# A full disk while a scenario's result is written: that scenario fails with "disk full at PATH",
# the others are written, the run exits 4; --resume once there is room redoes only that one.
add_test(NAME wrft_run_disk_full
         COMMAND ${CMAKE_COMMAND} -E env bash -c
           "D=${CMAKE_BINARY_DIR}/disk-full-run && rm -rf $D && mkdir -p $D/episodes && ln -s /dev/full $D/episodes/0001_red_light_000.json.tmp && $<TARGET_FILE:wrft> run --suite smoke --policy constant-velocity --out $D; echo first-rc=$? && ls $D/episodes | grep -c 'json$' && rm -f $D/episodes/0001_red_light_000.json.tmp && $<TARGET_FILE:wrft> run --suite smoke --policy constant-velocity --out $D --resume; echo resume-rc=$?")
set_tests_properties(wrft_run_disk_full PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION
  "red_light_000 FAILED: disk full at [^\n]*0001_red_light_000.json.tmp.*first-rc=4\n4\n.*\\[2/5\\] red_light_000 +PDMS.*mean PDMS [0-9.]+ over 5 scenario.*resume-rc=0")

# The Slurm array script's command lines with the scheduler's variables set by hand (2 shards):
# the merged run's scores equal one run's, byte for byte.
add_test(NAME slurm_array_shards_merge_to_one_run
         COMMAND ${CMAKE_COMMAND} -E env bash -c
           "D=${CMAKE_BINARY_DIR}/slurm-array && rm -rf $D && for i in 0 1; do SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_COUNT=2 SUITE=smoke POLICY=constant-velocity OUT=$D WRFT=$<TARGET_FILE:wrft> bash ${PROJECT_SOURCE_DIR}/scripts/slurm/wrft-array.sbatch > /dev/null || exit 1; done && $<TARGET_FILE:wrft> merge $D/shard-0 $D/shard-1 --out $D/merged && $<TARGET_FILE:wrft> run --suite smoke --policy constant-velocity --out $D/single > /dev/null && cmp $D/merged/scores.csv $D/single/scores.csv && echo merged-equals-single")
set_tests_properties(slurm_array_shards_merge_to_one_run PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "merged-equals-single")

# EPDMS columns with the previous frame's plan (EC): the same straight drive gives EC 1, a plan
# that suddenly brakes EC 0, and EPDMS = (5 EP + 5 TTC + 2 LK + 2 HC + 2 EC) / 16 of its columns.
add_test(NAME wrft_score_epdms
         COMMAND wrft score --scene ${WRFT_SCORE_FIXTURES}/two_lane_parked_car.scene.json
                 --trajectories ${WRFT_SCORE_FIXTURES}/batch.plans.jsonl --epdms
                 --previous-scene ${WRFT_SCORE_FIXTURES}/two_lane_parked_car_previous.scene.json
                 --previous-trajectory ${WRFT_SCORE_FIXTURES}/straight_10mps.plan.json)
set_tests_properties(wrft_score_epdms PROPERTIES PASS_REGULAR_EXPRESSION
  "plan 0 [^\n]*\n  v2.2 [^\n]*EC 1.0000  EPDMS 1.0000\nplan 1[^\n]*\nplan 2 [^\n]*\n  v2.2 [^\n]*EP 0.2903  TTC 1.0000  LK 1.0000  HC 1.0000  EC 0.0000  EPDMS 0.6532")
add_test(NAME wrft_score_json
         COMMAND wrft score --scene ${WRFT_SCORE_FIXTURES}/two_lane_parked_car.scene.json
                 --trajectory ${WRFT_SCORE_FIXTURES}/straight_10mps.plan.json --json)
set_tests_properties(wrft_score_json PROPERTIES PASS_REGULAR_EXPRESSION
  "\"angular_acceleration\".*\"comfort_checks\"")
# WRFT_DUMP_SCENES end to end: each dumped window, scored again by `wrft score`, gives the closed
# loop's PDMS and DAC (the scene file carries the polygons the run scored against), on a curved
# two-way road where the shipped imitation policy's plans (the shipped inference, tracker shaping
# included) leave the drivable area in some windows; the shipped RFT policy's no longer do there
# since stage AQ, so it would not test the off-road windows.
add_test(NAME wrft_dumped_scenes_rescore_as_in_the_closed_loop
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/dumped_scenes_rescore.py $<TARGET_FILE:wrft>
                 ${CMAKE_BINARY_DIR}/dumped-scenes ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/suites/rural_curves_one.yaml
                 worldrft-il)
set_tests_properties(wrft_dumped_scenes_rescore_as_in_the_closed_loop PROPERTIES TIMEOUT 300
  ENVIRONMENT WRFT_TORCH_THREADS=1)
add_test(NAME wrft_score_missing_scene
         COMMAND wrft score --scene ${WRFT_SCORE_FIXTURES}/no_such.scene.json
                 --trajectory ${WRFT_SCORE_FIXTURES}/straight_10mps.plan.json)
set_tests_properties(wrft_score_missing_scene PROPERTIES
  PASS_REGULAR_EXPRESSION "no_such.scene.json: cannot open scene file")

wrft_add_test(harness_world_test
  SOURCES harness/sim/world_test.cc
  LIBS wrft_harness wrft_scenarios wrft_scoring wrft::sumo)
target_include_directories(harness_world_test PRIVATE ${PROJECT_SOURCE_DIR})

# The sumo-expert's curve speed on hand-built paths.
wrft_add_test(harness_curve_speed_test
  SOURCES harness/sim/curve_speed_test.cc
  LIBS wrft_harness_sim)
target_include_directories(harness_curve_speed_test PRIVATE ${PROJECT_SOURCE_DIR})

# nuPlan's closed-loop score and collision events on a road built in the test.
wrft_add_test(harness_eval_test
  SOURCES harness/eval/closed_loop_score_test.cc harness/eval/results_test.cc
          harness/eval/what_if_test.cc harness/eval/compare_test.cc
          harness/eval/policy_test.cc harness/eval/plan_blend_test.cc
          harness/eval/tracker_inverse_test.cc harness/eval/plan_forward_test.cc
          harness/eval/plan_lead_stop_test.cc
          scoring/scene_builder.cc
  LIBS wrft_harness_eval wrft_scoring nlohmann_json::nlohmann_json)
target_include_directories(harness_eval_test PRIVATE ${PROJECT_SOURCE_DIR})

# Every parser under a fixed-seed mutation run of 10,000 inputs per target (no crash, no hang,
# success or a clear error naming the file).
wrft_add_test(fuzz_test
  SOURCES fuzz/parsers_fuzz_test.cc
  LIBS wrft_scoring wrft_scenarios wrft_render)
target_include_directories(fuzz_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(fuzz_test PRIVATE WRFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Map extraction on networks built by netconvert as OSM conversions make them.
wrft_add_test(harness_sumo_map_test
  SOURCES harness/sim/sumo_map_test.cc
  LIBS wrft_harness wrft_scenarios wrft_scoring wrft::sumo)
target_include_directories(harness_sumo_map_test PRIVATE ${PROJECT_SOURCE_DIR})

# The same World over libtraci (a headless sumo process) and the sumo-gui viewer built on it.
wrft_add_test(harness_world_remote_test
  SOURCES harness/sim/world_remote_test.cc
  LIBS wrft_harness wrft_scenarios wrft_scoring ${OpenCV_LIBS})
target_include_directories(harness_world_remote_test PRIVATE ${PROJECT_SOURCE_DIR})
# sumo-gui for real, in a virtual X server (xvfb, installed by scripts/install-deps.sh): the window
# test above, and `wrft run --sumo-gui` scoring exactly as a headless run.
add_test(NAME sumo_gui_window_in_xvfb
         COMMAND xvfb-run -a $<TARGET_FILE:harness_world_remote_test>
                 --gtest_filter=SumoGuiWindow.*)
set_tests_properties(sumo_gui_window_in_xvfb PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "\\[       OK \\] SumoGuiWindow.ShowsTheEgoAndItsPlan"
  FAIL_REGULAR_EXPRESSION "SKIPPED|FAILED")
add_test(NAME sumo_gui_run_in_xvfb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sumo_gui_run_in_xvfb.sh $<TARGET_FILE:wrft>
                 ${CMAKE_BINARY_DIR}/sumo-gui-check)
set_tests_properties(sumo_gui_run_in_xvfb PROPERTIES TIMEOUT 300)

wrft_add_test(scenarios_test
  SOURCES scenarios/scenario_loader_test.cc scenarios/scenario_writer_test.cc
  LIBS wrft_scenarios)

# Every shipped suite loads and each scenario runs 2 s in SUMO.
add_test(NAME wrft_scenarios_check COMMAND wrft scenarios check --run 2)
set_tests_properties(wrft_scenarios_check PROPERTIES PASS_REGULAR_EXPRESSION "0 problems" TIMEOUT 300)

# A scenario of a suite render does not search by default: refused with the way to find it,
# rendered with --suite, and shown to a file and rendered from that file (the same frame). Fails
# by exit code: every step must succeed and the refusal must say what to do.
add_test(NAME wrft_scenarios_show_then_render
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/show_then_render.sh $<TARGET_FILE:wrft>
                 ${CMAKE_BINARY_DIR}/show-render)
set_tests_properties(wrft_scenarios_show_then_render PROPERTIES TIMEOUT 120)

wrft_add_test(render_test
  SOURCES render/renderer_test.cc
  LIBS wrft_render)

wrft_add_test(model_test
  SOURCES model/model_test.cc model/previous_frame_test.cc model/lead_head_test.cc
  LIBS wrft_model wrft_render)

# Suites ranked by measured difficulty.
wrft_add_test(harness_scenarios_rank_test
  SOURCES harness/cli/scenarios_rank_test.cc
  LIBS wrft_harness_cli wrft_scenarios nlohmann_json::nlohmann_json)
target_include_directories(harness_scenarios_rank_test PRIVATE ${PROJECT_SOURCE_DIR})

wrft_add_test(harness_run_test
  SOURCES harness/cli/run_test.cc
  LIBS wrft_harness wrft_scenarios wrft_model wrft_render nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_include_directories(harness_run_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(harness_run_test PRIVATE WRFT_EXE="$<TARGET_FILE:wrft>"
                           WRFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(harness_run_test wrft)

# The HTML report opens in headless Chromium with every picture decoded (skipped, exit 77, where
# Chromium is not installed).
add_test(NAME report_html_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_in_chromium.sh $<TARGET_FILE:wrft> ${CMAKE_BINARY_DIR}/report-check)
set_tests_properties(report_html_in_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# The regression benchmark of CI: smoke with the two committed baselines.
foreach(policy pdm-closed constant-velocity)
  add_test(NAME regress_smoke_${policy}
           COMMAND ${CMAKE_COMMAND} -E env bash -c
             "rm -rf ${CMAKE_BINARY_DIR}/regress-${policy} && $<TARGET_FILE:wrft> run --suite smoke --policy ${policy} --out ${CMAKE_BINARY_DIR}/regress-${policy} && $<TARGET_FILE:wrft> regress --baseline ${PROJECT_SOURCE_DIR}/results/baselines/smoke-${policy}.json --run ${CMAKE_BINARY_DIR}/regress-${policy} && $<TARGET_FILE:wrft> regress --metric epdms --baseline ${PROJECT_SOURCE_DIR}/results/baselines/smoke-${policy}.json --run ${CMAKE_BINARY_DIR}/regress-${policy}")
  set_tests_properties(regress_smoke_${policy} PROPERTIES TIMEOUT 300)
endforeach()

# harness/train/pdms_reward: each sample scored as the closed loop scores a window (no torch).
wrft_add_test(harness_pdms_reward_test
  SOURCES harness/train/pdms_reward_test.cc scoring/scene_builder.cc
  LIBS wrft_harness_train)
target_include_directories(harness_pdms_reward_test PRIVATE ${PROJECT_SOURCE_DIR})

# harness/train: dataset, spatial paths, reward, GRPO step; collect -> train -> rft on smoke.
wrft_add_test(harness_train_test
  SOURCES harness/train/train_test.cc
  LIBS wrft_harness_train wrft_model)
target_include_directories(harness_train_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(harness_train_test PRIVATE WRFT_EXECUTABLE="$<TARGET_FILE:wrft>")
add_dependencies(harness_train_test wrft)

# A process that dies inside a scenario (here a Python policy that aborts once, as a segfault in a
# user's model or an assertion inside libsumo would) loses nothing: with --jobs 2 the parent
# restarts the worker, that scenario is recorded as failed and the rest run; with one process,
# --resume records it as failed and goes on. Both end with 4 scenarios scored and 1 failed.
if(WRFT_PYTHON_EXECUTABLE)
  set(crash_policy "python:${CMAKE_CURRENT_SOURCE_DIR}/fixtures/policies/crash_once.py:CrashOnce")
  add_test(NAME wrft_run_worker_crash
           COMMAND ${CMAKE_COMMAND} -E env bash -c
             "D=${CMAKE_BINARY_DIR}/worker-crash && rm -rf $D && mkdir -p $D && export CRASH_FLAG=$D/flag && touch $CRASH_FLAG && $<TARGET_FILE:wrft> run --suite smoke --policy ${crash_policy} --jobs 2 --out $D/two 2>&1; echo rc=$? && touch $CRASH_FLAG && ($<TARGET_FILE:wrft> run --suite smoke --policy ${crash_policy} --out $D/one > $D/one.log 2>&1); echo rc1=$? && $<TARGET_FILE:wrft> run --suite smoke --policy ${crash_policy} --out $D/one --resume 2>&1; echo rc2=$?")
  set_tests_properties(wrft_run_worker_crash PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;WRFT_TORCH_THREADS=1"
    PASS_REGULAR_EXPRESSION
    "died [(]signal 6[)] inside a scenario; restarting it.*over 4 scenario[(]s[)] [(]1 failed[)].*rc=3.*rc1=134.*recorded as failed on --resume.*over 4 scenario[(]s[)] [(]1 failed[)].*rc2=3")
endif()

# The Python API (python/): wrft.score against `wrft score`, an Env episode against `wrft run`,
# Python policies in `wrft run` (two workers equal one; a raising policy fails its scenario).
# Registered when the module was built (Debian's python3 with pybind11 and numpy).
if(WRFT_PYTHON_EXECUTABLE)
  add_test(NAME python_api_test
           COMMAND ${WRFT_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_wrft.py)
  set_tests_properties(python_api_test PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;WRFT_EXECUTABLE=$<TARGET_FILE:wrft>;WRFT_SOURCE_DIR=${PROJECT_SOURCE_DIR};WRFT_TORCH_THREADS=1;OMP_NUM_THREADS=1")
endif()
