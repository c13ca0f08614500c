# Unsignalised T-junction: turning left from the minor road across the priority road.
family: tjunction_left
count: 10
seed_base: 11000
tags: [unprotected_left, junction, turn, hard]
vary:
  traffic.flows.0.vehicles_per_hour: [300, 900]
  ego.start.position_m: [120, 170]
base:
  network: ../nets/tjunction/tjunction.net.xml
  duration_s: 18
  traffic:
    warmup_s: 30
    flows:
      - {from: w_in, to: e_out, vehicles_per_hour: 600}
      - {from: e_in, to: w_out, vehicles_per_hour: 600}
  ego:
    route: [s_in, w_out]
    start: {lane: 0, position_m: 150, speed_mps: 7}
