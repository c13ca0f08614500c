# Entering a single-lane roundabout and leaving at the opposite exit.
family: roundabout
count: 10
seed_base: 10000
tags: [roundabout, junction]
vary:
  traffic.flows.0.vehicles_per_hour: [300, 900]
  ego.start.speed_mps: [6, 11]
base:
  network: ../nets/roundabout/roundabout.net.xml
  duration_s: 20
  traffic:
    warmup_s: 30
    flows:
      - {from: n_in, to: s_out, vehicles_per_hour: 500}
      - {from: w_in, to: e_out, vehicles_per_hour: 300}
      - {from: s_in, to: n_out, vehicles_per_hour: 300}
  ego:
    route: [e_in, ring0, ring1, ring2, ring3, w_out]
    start: {lane: 0, position_m: 40, speed_mps: 9}
