# GRPO states with the standing car in three places (model/weights/README.md, stage BB): navtrain's
# 1,080 scenarios, navtrain_speed_stop's 90 stop_and_go, and 90 each of stopped_vehicle moved to
# two other bends of the same road. Against navtrain_mix (stages AJ-AT) the 180 extra
# stopped_vehicle scenarios, all in stopped_vehicle's own bend there, stand in other bends here.
# None of its seeds meets a benchmark, validation or probe suite (a test checks it).
name: navtrain_places
include: [navtrain.yaml]
families:
  - {file: ../families/stop_and_go.yaml, count: 90, first_index: 1100}
  - {file: ../families/stopped_vehicle_left_bend.yaml, count: 90, first_index: 0}
  - {file: ../families/stopped_vehicle_right_bend_ahead.yaml, count: 90, first_index: 0}
