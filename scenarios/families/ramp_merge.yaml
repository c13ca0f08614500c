# Merging from an on-ramp onto a busy motorway through the acceleration lane.
family: ramp_merge
count: 10
seed_base: 5000
tags: [merge, hard]
vary:
  traffic.flows.0.vehicles_per_hour: [1500, 3600]
  ego.start.speed_mps: [10, 16]
base:
  network: ../nets/merge/merge.net.xml
  duration_s: 15
  traffic:
    warmup_s: 25
    flows:
      - {from: main_in, to: main_out, vehicles_per_hour: 2500, depart_lane: random}
  ego:
    route: [ramp, merge, main_out]
    start: {lane: 0, position_m: 30, speed_mps: 13}
