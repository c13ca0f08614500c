# A vehicle in the neighbouring lane is forced to change into the ego's lane just ahead of it.
family: cut_in
count: 10
seed_base: 6000
tags: [cut_in, hard]
vary:
  events.0.time_s: [1.0, 4.0]
  traffic.flows.0.vehicles_per_hour: [2400, 4000]
base:
  network: ../nets/merge/merge.net.xml
  duration_s: 12
  traffic:
    warmup_s: 25
    flows:
      - {from: main_in, to: main_out, vehicles_per_hour: 3000, depart_lane: random}
  ego:
    route: [main_in, merge, main_out]
    start: {lane: 1, position_m: 40, speed_mps: 20}
  events:
    - {type: cut_in, time_s: 2.0}
