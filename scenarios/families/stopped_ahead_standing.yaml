# A probe, not a benchmark family (no training suite draws it): stopped_ahead with the ego
# standing (0-0.2 m/s) and a car standing 30-50 m ahead in its lane. A planner should set off
# and stop short of it; one that drives into it does not take the car for a standing one, one
# that never sets off copies its own standstill.
family: stopped_ahead_standing
count: 16
seed_base: 95100
tags: [stopped_vehicle, rural, probe]
vary:
  events.0.position_m: [90, 110]
  ego.start.speed_mps: [0, 0.2]
base:
  network: ../nets/rural_curvy/rural_curvy.net.xml
  duration_s: 15
  traffic:
    warmup_s: 20
    flows:
      - {from: west, to: west, vehicles_per_hour: 500}
  ego:
    route: [east]
    start: {lane: 0, position_m: 60, speed_mps: 0}
  events:
    - {type: stopped_vehicle, time_s: 0.0, lane: east_0, position_m: 100}
