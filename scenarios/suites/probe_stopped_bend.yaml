# A probe (model/weights/README.md, stage BA): does a planner stop for stopped_vehicle's standing
# car because it sees it, or because it has learned the bend where every training and benchmark
# instance places it? 16 scenarios each with the car in that bend (stopped_bend_trained: the
# family's own placement on new seeds), in the mirror bend half a period on, and in the same bend
# one period on; the same gap to the ego's start in all three. Not a benchmark.
name: probe_stopped_bend
families:
  - {file: ../families/stopped_bend_trained.yaml, count: 16, first_index: 0}
  - {file: ../families/stopped_bend_mirror.yaml, count: 16, first_index: 0}
  - {file: ../families/stopped_bend_period.yaml, count: 16, first_index: 0}
