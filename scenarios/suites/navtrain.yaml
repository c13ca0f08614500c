# The training suite: 90 scenarios of every family (1,080 in all), instances 1000..1089 of each
# family, so its seeds never meet navmini's, hard's or navtest's (a test checks it).
name: navtrain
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
