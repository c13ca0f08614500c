# A probe, not a benchmark family (no training suite draws it): stopped_ahead_fast at half the
# speed: the ego at 6-9 m/s, the car standing 40-70 m ahead. Between stopped_ahead (2-4 m/s) and
# stopped_ahead_fast (12-18 m/s), it shows how a planner's braking for a standing car it sees
# depends on the speed it drives.
family: stopped_ahead_mid
count: 16
seed_base: 96600
tags: [stopped_vehicle, rural, probe]
vary:
  events.0.position_m: [100, 130]
  ego.start.speed_mps: [6, 9]
base:
  network: ../nets/rural_curvy/rural_curvy.net.xml
  duration_s: 15
  traffic:
    warmup_s: 20
    flows:
      - {from: west, to: west, vehicles_per_hour: 500}
  ego:
    route: [east]
    start: {lane: 0, position_m: 60, speed_mps: 8}
  events:
    - {type: stopped_vehicle, time_s: 0.0, lane: east_0, position_m: 115}
