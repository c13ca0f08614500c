# A training family only (model/weights/README.md, stage BB): stopped_vehicle's car in the centre
# of the right-hand bend one period of the road on from the one before stopped_vehicle's place
# (520-630 m along east_0; stopped_vehicle's cars stand at 150-260 m, where that bend ends), the
# ego's start 90-200 m behind. The probe's mirror bend (400-510 m) and the bend one period on from
# stopped_vehicle's place (633-743 m) are left untrained.
family: stopped_vehicle_right_bend_ahead
count: 10
seed_base: 98300
tags: [stopped_vehicle, rural, training]
vary:
  events.0.position_m: [520, 630]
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
    start: {lane: 0, position_m: 430, speed_mps: 16}
  events:
    - {type: stopped_vehicle, time_s: 0.0, lane: east_0, position_m: 575}
