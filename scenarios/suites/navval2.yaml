# A second validation suite of navval_large's size for confirming a choice made there (stage AS of
# model/weights/README.md): 30 instances of every family (360 scenarios), instances 4000-4029,
# which no other suite uses. Never a reported result.
name: navval2
families:
  - {file: ../families/lane_follow_dense.yaml, count: 30, first_index: 4000}
  - {file: ../families/stop_and_go.yaml, count: 30, first_index: 4000}
  - {file: ../families/unprotected_left.yaml, count: 30, first_index: 4000}
  - {file: ../families/right_turn_pedestrians.yaml, count: 30, first_index: 4000}
  - {file: ../families/ramp_merge.yaml, count: 30, first_index: 4000}
  - {file: ../families/cut_in.yaml, count: 30, first_index: 4000}
  - {file: ../families/red_light.yaml, count: 30, first_index: 4000}
  - {file: ../families/stopped_vehicle.yaml, count: 30, first_index: 4000}
  - {file: ../families/pedestrian_crossing.yaml, count: 30, first_index: 4000}
  - {file: ../families/roundabout.yaml, count: 30, first_index: 4000}
  - {file: ../families/tjunction_left.yaml, count: 30, first_index: 4000}
  - {file: ../families/rural_curves.yaml, count: 30, first_index: 4000}
