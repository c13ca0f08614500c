# GRPO states (model/weights/README.md, stage M): navtrain (instances 1000..1089 of every family)
# plus 180 scenarios of a car standing in clear view ahead (stopped_ahead_train, seeds 97000..),
# the case every learned checkpoint drove into. Training only: a test checks that its seeds meet
# no benchmark's and no validation scenario's.
name: navtrain_stop
include: [navtrain.yaml]
families:
  - {file: ../families/stopped_ahead_train.yaml, count: 180, first_index: 0}
