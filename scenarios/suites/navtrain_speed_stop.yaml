# A DAgger round on the standing car met at speed (model/weights/README.md, stage T): 180
# stopped_vehicle and 90 stop_and_go training scenarios on instances 1100.., which no other suite
# draws (navtrain takes 1000..1089), so their seeds meet no benchmark and no validation suite (a
# test checks it).
name: navtrain_speed_stop
families:
  - {file: ../families/stopped_vehicle.yaml, count: 180, first_index: 1100}
  - {file: ../families/stop_and_go.yaml, count: 90, first_index: 1100}
