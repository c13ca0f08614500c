# A validation suite for choosing among training runs (RFT seeds): 9 instances of every family
# (108 scenarios) whose seeds (3000-3008) no other suite uses; never a reported result.
name: navval
families:
  - {file: ../families/lane_follow_dense.yaml, count: 9, first_index: 3000}
  - {file: ../families/stop_and_go.yaml, count: 9, first_index: 3000}
  - {file: ../families/unprotected_left.yaml, count: 9, first_index: 3000}
  - {file: ../families/right_turn_pedestrians.yaml, count: 9, first_index: 3000}
  - {file: ../families/ramp_merge.yaml, count: 9, first_index: 3000}
  - {file: ../families/cut_in.yaml, count: 9, first_index: 3000}
  - {file: ../families/red_light.yaml, count: 9, first_index: 3000}
  - {file: ../families/stopped_vehicle.yaml, count: 9, first_index: 3000}
  - {file: ../families/pedestrian_crossing.yaml, count: 9, first_index: 3000}
  - {file: ../families/roundabout.yaml, count: 9, first_index: 3000}
  - {file: ../families/tjunction_left.yaml, count: 9, first_index: 3000}
  - {file: ../families/rural_curves.yaml, count: 9, first_index: 3000}
