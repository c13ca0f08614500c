# A vehicle stopped in the ego's lane on a curvy two-lane rural road, oncoming traffic beside.
family: stopped_vehicle
count: 10
seed_base: 8000
tags: [stopped_vehicle, rural, hard]
vary:
  events.0.position_m: [150, 260]
  ego.start.speed_mps: [12, 20]
base:
  network: ../nets/rural_curvy/rural_curvy.net.xml
  duration_s: 15
  traffic:
    warmup_s: 20
    flows:
      - {from: west, to: west, vehicles_per_hour: 500}
  ego:
    route: [east]
    start: {lane: 0, position_m: 60, speed_mps: 16}
  events:
    - {type: stopped_vehicle, time_s: 0.0, lane: east_0, position_m: 200}
