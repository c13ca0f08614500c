# Lane following on a three-lane motorway in dense traffic.
family: lane_follow_dense
count: 10
seed_base: 1000
tags: [lane_following, dense]
vary:
  traffic.flows.0.vehicles_per_hour: [2400, 4200]
  ego.start.speed_mps: [12, 22]
  ego.start.position_m: [20, 120]
base:
  network: ../nets/merge/merge.net.xml
  duration_s: 15
  traffic:
    warmup_s: 25
    flows:
      - {from: main_in, to: main_out, vehicles_per_hour: 3000, depart_lane: random}
      - {from: ramp, to: main_out, vehicles_per_hour: 400}
  ego:
    route: [main_in, merge, main_out]
    start: {lane: 1, position_m: 60, speed_mps: 18}
