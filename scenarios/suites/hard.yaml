# The dangerous half: dense junctions, cut-ins, unprotected turns, pedestrians, blocked lanes.
name: hard
families:
  - {file: ../families/unprotected_left.yaml, count: 10}
  - {file: ../families/right_turn_pedestrians.yaml, count: 10}
  - {file: ../families/ramp_merge.yaml, count: 10}
  - {file: ../families/cut_in.yaml, count: 10}
  - {file: ../families/stopped_vehicle.yaml, count: 10}
  - {file: ../families/pedestrian_crossing.yaml, count: 5}
  - {file: ../families/tjunction_left.yaml, count: 5}
