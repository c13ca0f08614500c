# GRPO states weighted towards stopping (model/weights/README.md, stage U): navtrain's 1,080
# scenarios plus navtrain_speed_stop's 270 (180 stopped_vehicle and 90 stop_and_go on instances
# 1100.., which no other suite draws), so 270 of its 1,350 scenarios meet a standing car and 180
# a lead that stops and goes (navtrain: 90 and 90 of 1,080). Its seeds are exactly those two
# suites' (a test checks it).
name: navtrain_mix
families:
  - {file: ../families/lane_follow_dense.yaml, count: 90, first_index: 1000}
  - {file: ../families/stop_and_go.yaml, count: 90, first_index: 1000}
  - {file: ../families/unprotected_left.yaml, count: 90, first_index: 1000}
  - {file: ../families/right_turn_pedestrians.yaml, count: 90, first_index: 1000}
  - {file: ../families/ramp_merge.yaml, count: 90, first_index: 1000}
  - {file: ../families/cut_in.yaml, count: 90, first_index: 1000}
  - {file: ../families/red_light.yaml, count: 90, first_index: 1000}
  - {file: ../families/stopped_vehicle.yaml, count: 90, first_index: 1000}
  - {file: ../families/pedestrian_crossing.yaml, count: 90, first_index: 1000}
  - {file: ../families/roundabout.yaml, count: 90, first_index: 1000}
  - {file: ../families/tjunction_left.yaml, count: 90, first_index: 1000}
  - {file: ../families/rural_curves.yaml, count: 90, first_index: 1000}
  - {file: ../families/stopped_vehicle.yaml, count: 180, first_index: 1100}
  - {file: ../families/stop_and_go.yaml, count: 90, first_index: 1100}
