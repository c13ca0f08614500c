# GRPO states for a third round (model/weights/README.md, stage X2): navtrain_mix without its
# ramp_merge and unprotected_left families, the two that earlier rounds on the mix lost. Its
# scenarios are navtrain_speed_stop's 270, then navtrain's other ten families (900), in this
# order (the order GRPO draws its episodes in). Training only: a test checks that it is a part of
# navtrain_mix.
name: navtrain_mix_noturns
include: [navtrain_speed_stop.yaml]
families:
  - {file: ../families/lane_follow_dense.yaml, count: 90, first_index: 1000}
  - {file: ../families/stop_and_go.yaml, count: 90, first_index: 1000}
  - {file: ../families/right_turn_pedestrians.yaml, count: 90, first_index: 1000}
  - {file: ../families/cut_in.yaml, count: 90, first_index: 1000}
  - {file: ../families/red_light.yaml, count: 90, first_index: 1000}
  - {file: ../families/stopped_vehicle.yaml, count: 90, first_index: 1000}
  - {file: ../families/pedestrian_crossing.yaml, count: 90, first_index: 1000}
  - {file: ../families/roundabout.yaml, count: 90, first_index: 1000}
  - {file: ../families/tjunction_left.yaml, count: 90, first_index: 1000}
  - {file: ../families/rural_curves.yaml, count: 90, first_index: 1000}
