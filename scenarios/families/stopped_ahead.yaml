# A probe, not a benchmark family (no training suite draws it): the stopped_vehicle road with the
# car already 30-50 m ahead of a slow ego (2-4 m/s), so that it is many pixels wide in the tiny
# view from the first frame. A planner that sees it and knows it stands stops short; one that
# takes every car ahead for a lead driving at its own speed drives into it. GRPO's training
# family of the same case is stopped_ahead_train (other seeds, wider ranges).
family: stopped_ahead
count: 16
seed_base: 95000
tags: [stopped_vehicle, rural, probe]
vary:
  events.0.position_m: [90, 110]
  ego.start.speed_mps: [2, 4]
base:
  network: ../nets/rural_curvy/rural_curvy.net.xml
  duration_s: 15
  traffic:
    warmup_s: 20
    flows:
      - {from: west, to: west, vehicles_per_hour: 500}
  ego:
    route: [east]
    start: {lane: 0, position_m: 60, speed_mps: 3}
  events:
    - {type: stopped_vehicle, time_s: 0.0, lane: east_0, position_m: 100}
