# A probe, not a benchmark family (no training suite draws it): the stopped_vehicle road with the
# ego at speed (12-18 m/s) and the car standing 70-120 m ahead, room enough for PDM-Closed to stop
# short within its comfort limits in every scenario. stopped_ahead asks whether a planner stops for
# a car it sees clearly while it rolls slowly; this one asks whether it still does at speed, where
# a car ahead in the demonstrations is almost always a lead driving on.
family: stopped_ahead_fast
count: 16
seed_base: 96500
tags: [stopped_vehicle, rural, probe]
vary:
  events.0.position_m: [130, 180]
  ego.start.speed_mps: [12, 18]
base:
  network: ../nets/rural_curvy/rural_curvy.net.xml
  duration_s: 15
  traffic:
    warmup_s: 20
    flows:
      - {from: west, to: west, vehicles_per_hour: 500}
  ego:
    route: [east]
    start: {lane: 0, position_m: 60, speed_mps: 15}
  events:
    - {type: stopped_vehicle, time_s: 0.0, lane: east_0, position_m: 150}
