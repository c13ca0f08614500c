# A probe (model/weights/README.md, stage L): a car standing 30-50 m ahead in the ego's lane on
# the rural road, 16 scenarios with the ego rolling slowly (2-4 m/s) and 16 with it standing.
# Not a benchmark: a diagnostic of whether a planner stops for a car it sees clearly (many pixels
# wide in the tiny view from the first frame) and sets off towards it when standing.
name: probe_stopped_ahead
families:
  - {file: ../families/stopped_ahead.yaml, count: 16, first_index: 0}
  - {file: ../families/stopped_ahead_standing.yaml, count: 16, first_index: 0}
