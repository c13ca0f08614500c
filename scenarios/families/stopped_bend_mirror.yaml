# A probe, not a benchmark family (no training or benchmark suite draws it): stopped_vehicle's car
# standing in the ego's lane 90-200 m ahead of the ego's start, in the mirror bend half a period on
# (the road is a sine of period 450 m in x; stopped_vehicle's cars all stand in one of its bends).
# probe_stopped_bend compares the three: a planner that sees the car stops as often in each; one
# that has learned where the car stands stops in the trained bend only.
family: stopped_bend_mirror
count: 16
seed_base: 97200
tags: [stopped_vehicle, rural, probe]
vary:
  events.0.position_m: [400, 510]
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
    start: {lane: 0, position_m: 310, speed_mps: 16}
  events:
    - {type: stopped_vehicle, time_s: 0.0, lane: east_0, position_m: 455}
