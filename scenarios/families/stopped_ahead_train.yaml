# Training states for GRPO (suite navtrain_stop), not a benchmark: the stopped_vehicle road with
# a car standing 20-95 m ahead of an ego at 0-10 m/s, so that the car is in clear view from the
# first plan and braking in time is possible. Wider than the probe (stopped_ahead*, 30-50 m,
# 0-4 m/s) and with seeds of its own (97000 + index), so the probe's scenarios are never drawn.
family: stopped_ahead_train
count: 180
seed_base: 97000
tags: [stopped_vehicle, rural, training]
vary:
  events.0.position_m: [85, 160]
  ego.start.speed_mps: [0, 10]
base:
  network: ../nets/rural_curvy/rural_curvy.net.xml
  duration_s: 15
  traffic:
    warmup_s: 20
    flows:
      - {from: west, to: west, vehicles_per_hour: 500}
  ego:
    route: [east]
    start: {lane: 0, position_m: 60, speed_mps: 5}
  events:
    - {type: stopped_vehicle, time_s: 0.0, lane: east_0, position_m: 120}
