# A probe (model/weights/README.md, stage L): 16 scenarios of a car standing 30-50 m ahead of a
# slow ego on the rural road. Not a benchmark: a diagnostic of whether a planner stops for a car
# it sees clearly.
name: probe_stopped_ahead
families:
  - {file: ../families/stopped_ahead.yaml, count: 16, first_index: 0}
