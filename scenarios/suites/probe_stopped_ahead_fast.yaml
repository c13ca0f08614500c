# A probe (model/weights/README.md, stage T): a car standing 70-120 m ahead in the ego's lane on the
# rural road, the ego at 12-18 m/s. Not a benchmark: a diagnostic of whether a planner brakes for a
# standing car at speed (PDM-Closed stops short in all 16; docs/scenarios.md).
name: probe_stopped_ahead_fast
families:
  - {file: ../families/stopped_ahead_fast.yaml, count: 16, first_index: 0}
