# A larger validation suite for choosing among training runs (RFT seeds): 30 instances of every
# family (360 scenarios), instances 3009-3038, which no other suite uses (navval has 3000-3008);
# navval's 108 cannot separate runs a few hundredths apart. Never a reported result.
name: navval_large
families:
  - {file: ../families/lane_follow_dense.yaml, count: 30, first_index: 3009}
  - {file: ../families/stop_and_go.yaml, count: 30, first_index: 3009}
  - {file: ../families/unprotected_left.yaml, count: 30, first_index: 3009}
  - {file: ../families/right_turn_pedestrians.yaml, count: 30, first_index: 3009}
  - {file: ../families/ramp_merge.yaml, count: 30, first_index: 3009}
  - {file: ../families/cut_in.yaml, count: 30, first_index: 3009}
  - {file: ../families/red_light.yaml, count: 30, first_index: 3009}
  - {file: ../families/stopped_vehicle.yaml, count: 30, first_index: 3009}
  - {file: ../families/pedestrian_crossing.yaml, count: 30, first_index: 3009}
  - {file: ../families/roundabout.yaml, count: 30, first_index: 3009}
  - {file: ../families/tjunction_left.yaml, count: 30, first_index: 3009}
  - {file: ../families/rural_curves.yaml, count: 30, first_index: 3009}
