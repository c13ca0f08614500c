# Straight through a signalised intersection in queueing traffic: stop at red, go at green.
family: stop_and_go
count: 10
seed_base: 2000
tags: [stop_and_go, intersection, traffic_light]
vary:
  traffic.flows.0.vehicles_per_hour: [600, 1400]
  ego.start.position_m: [40, 120]
base:
  network: ../nets/intersection4/intersection4.net.xml
  duration_s: 20
  traffic:
    warmup_s: 30
    flows:
      - {from: w_in, to: e_out, vehicles_per_hour: 900}
      - {from: e_in, to: w_out, vehicles_per_hour: 700}
      - {from: n_in, to: s_out, vehicles_per_hour: 500}
      - {from: s_in, to: n_out, vehicles_per_hour: 500}
  ego:
    route: [w_in, e_out]
    start: {lane: 0, position_m: 80, speed_mps: 8}
