# The full benchmark: 600 scenarios, 50 per family, instances 200..249 (seeds seed_base + 200 ..
# seed_base + 249: disjoint from navmini's 0..9 and from navtrain's / navtrain_dagger's 1000..1089).
name: navtest
families:
  - {file: ../families/lane_follow_dense.yaml, count: 50, first_index: 200}
  - {file: ../families/stop_and_go.yaml, count: 50, first_index: 200}
  - {file: ../families/unprotected_left.yaml, count: 50, first_index: 200}
  - {file: ../families/right_turn_pedestrians.yaml, count: 50, first_index: 200}
  - {file: ../families/ramp_merge.yaml, count: 50, first_index: 200}
  - {file: ../families/cut_in.yaml, count: 50, first_index: 200}
  - {file: ../families/red_light.yaml, count: 50, first_index: 200}
  - {file: ../families/stopped_vehicle.yaml, count: 50, first_index: 200}
  - {file: ../families/pedestrian_crossing.yaml, count: 50, first_index: 200}
  - {file: ../families/roundabout.yaml, count: 50, first_index: 200}
  - {file: ../families/tjunction_left.yaml, count: 50, first_index: 200}
  - {file: ../families/rural_curves.yaml, count: 50, first_index: 200}
