# DAgger's suite: the first 45 of navtrain's 90 instances of every family (540 scenarios), so
# a learner-driven collection round covers every family in half the time.
name: navtrain_dagger
families:
  - {file: ../families/lane_follow_dense.yaml, count: 45, first_index: 1000}
  - {file: ../families/stop_and_go.yaml, count: 45, first_index: 1000}
  - {file: ../families/unprotected_left.yaml, count: 45, first_index: 1000}
  - {file: ../families/right_turn_pedestrians.yaml, count: 45, first_index: 1000}
  - {file: ../families/ramp_merge.yaml, count: 45, first_index: 1000}
  - {file: ../families/cut_in.yaml, count: 45, first_index: 1000}
  - {file: ../families/red_light.yaml, count: 45, first_index: 1000}
  - {file: ../families/stopped_vehicle.yaml, count: 45, first_index: 1000}
  - {file: ../families/pedestrian_crossing.yaml, count: 45, first_index: 1000}
  - {file: ../families/roundabout.yaml, count: 45, first_index: 1000}
  - {file: ../families/tjunction_left.yaml, count: 45, first_index: 1000}
  - {file: ../families/rural_curves.yaml, count: 45, first_index: 1000}
