# A probe (model/weights/README.md, stage T): a car standing ahead in the ego's lane on the rural
# road, 16 scenarios with the ego at 6-9 m/s (the car 40-70 m ahead) and 16 at 12-18 m/s (70-120 m
# ahead). Not a benchmark: a diagnostic of whether a planner brakes for a standing car at speed
# (PDM-Closed stops short in all 32; docs/scenarios.md).
name: probe_stopped_ahead_speed
families:
  - {file: ../families/stopped_ahead_mid.yaml, count: 16, first_index: 0}
  - {file: ../families/stopped_ahead_fast.yaml, count: 16, first_index: 0}
