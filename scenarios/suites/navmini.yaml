# The default benchmark: about 100 scenarios across every family.
name: navmini
families:
  - {file: ../families/lane_follow_dense.yaml, count: 9}
  - {file: ../families/stop_and_go.yaml, count: 9}
  - {file: ../families/unprotected_left.yaml, count: 9}
  - {file: ../families/right_turn_pedestrians.yaml, count: 8}
  - {file: ../families/ramp_merge.yaml, count: 9}
  - {file: ../families/cut_in.yaml, count: 9}
  - {file: ../families/red_light.yaml, count: 8}
  - {file: ../families/stopped_vehicle.yaml, count: 8}
  - {file: ../families/pedestrian_crossing.yaml, count: 8}
  - {file: ../families/roundabout.yaml, count: 8}
  - {file: ../families/tjunction_left.yaml, count: 8}
  - {file: ../families/rural_curves.yaml, count: 7}
