# Imitation data with the standing car in other bends (model/weights/README.md, stage BC): the two
# moved stopped_vehicle families of navtrain_places, 90 each, scenario for scenario (a test checks
# it), so its seeds meet no benchmark, validation or probe suite either. For `wrft collect`.
name: navtrain_moved_cars
families:
  - {file: ../families/stopped_vehicle_left_bend.yaml, count: 90, first_index: 0}
  - {file: ../families/stopped_vehicle_right_bend_ahead.yaml, count: 90, first_index: 0}
