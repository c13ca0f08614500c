# A training family only (model/weights/README.md, stage BB): stopped_vehicle's car moved from the
# right-hand bend where every stopped_vehicle instance stands (position_m 150-260) to the centre of
# the next, left-hand bend (270-380 m along east_0), the ego's start moved with it (90-200 m
# behind). With the car in more than one place, the bend's shape stops being a cue for it. The
# probe's mirror bend (400-510 m) and the bend one period on (633-743 m) are left untrained.
family: stopped_vehicle_left_bend
count: 10
seed_base: 98100
tags: [stopped_vehicle, rural, training]
vary:
  events.0.position_m: [270, 380]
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
    start: {lane: 0, position_m: 180, speed_mps: 16}
  events:
    - {type: stopped_vehicle, time_s: 0.0, lane: east_0, position_m: 325}
