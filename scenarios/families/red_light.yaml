# Approaching a signal that turns red: the ego must stop at the stop line.
family: red_light
count: 10
seed_base: 7000
tags: [red_light, traffic_light, intersection]
vary:
  ego.start.speed_mps: [8, 13]
  ego.start.position_m: [80, 140]
base:
  network: ../nets/intersection4/intersection4.net.xml
  duration_s: 12
  traffic:
    warmup_s: 25
    flows:
      - {from: e_in, to: w_out, vehicles_per_hour: 500}
      - {from: w_in, to: e_out, vehicles_per_hour: 500}
      - {from: n_in, to: s_out, vehicles_per_hour: 300}
      - {from: s_in, to: n_out, vehicles_per_hour: 300}
  ego:
    route: [w_in, e_out]
    start: {lane: 1, position_m: 110, speed_mps: 11}
  events:
    - {type: red_light, time_s: 0.0, tls: c, duration_s: 30}
