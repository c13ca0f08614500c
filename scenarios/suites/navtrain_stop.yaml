# GRPO states (model/weights/README.md, stage M): navtrain (instances 1000..1089 of every family)
# plus 180 scenarios of a car standing in clear view ahead (stopped_ahead_train, seeds 97000..),
# the case every learned checkpoint drove into. Training only: a test checks that its seeds meet
# no benchmark's and no validation scenario's.
name: navtrain_stop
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
  - {file: ../families/stopped_ahead_train.yaml, count: 180, first_index: 0}
