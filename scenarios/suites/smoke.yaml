# Five short scenarios for CI: one each of lane following, signal, merge, cut-in and pedestrians.
name: smoke
families:
  - {file: ../families/lane_follow_dense.yaml, count: 1}
  - {file: ../families/red_light.yaml, count: 1}
  - {file: ../families/ramp_merge.yaml, count: 1}
  - {file: ../families/cut_in.yaml, count: 1}
  - {file: ../families/pedestrian_crossing.yaml, count: 1}
