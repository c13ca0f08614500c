# Unprotected left turn across oncoming traffic at a signalised intersection (permissive green).
family: unprotected_left
count: 10
seed_base: 3000
tags: [unprotected_left, intersection, turn, hard]
vary:
  traffic.flows.0.vehicles_per_hour: [500, 1200]
  ego.start.position_m: [100, 160]
base:
  network: ../nets/intersection4/intersection4.net.xml
  duration_s: 20
  traffic:
    warmup_s: 30
    flows:
      - {from: n_in, to: s_out, vehicles_per_hour: 800, depart_lane: best}
      - {from: e_in, to: w_out, vehicles_per_hour: 300}
      - {from: w_in, to: e_out, vehicles_per_hour: 300}
  ego:
    route: [s_in, w_out]
    start: {lane: 1, position_m: 130, speed_mps: 8}
