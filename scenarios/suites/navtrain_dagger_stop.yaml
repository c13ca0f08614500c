# A DAgger round on the standing car (model/weights/README.md, stage O): the learner drives, the
# expert labels, where every learned checkpoint drove into a car it could see. Training only: its
# scenarios are navtrain_stop's (stopped_ahead_train) and navtrain_dagger's (stopped_vehicle,
# stop_and_go), a test checks it.
name: navtrain_dagger_stop
families:
  - {file: ../families/stopped_ahead_train.yaml, count: 180, first_index: 0}
  - {file: ../families/stopped_vehicle.yaml, count: 45, first_index: 1000}
  - {file: ../families/stop_and_go.yaml, count: 45, first_index: 1000}
