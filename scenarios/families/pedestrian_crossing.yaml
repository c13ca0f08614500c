# A pedestrian steps out onto a crossing in front of the ego in the grid town.
family: pedestrian_crossing
count: 10
seed_base: 9000
tags: [pedestrian, urban, hard]
vary:
  events.0.time_s: [0.0, 4.0]
  ego.start.speed_mps: [6, 11]
base:
  network: ../nets/grid_town/grid_town.net.xml
  duration_s: 15
  traffic:
    warmup_s: 40
    flows:
      - {from: A1B1, to: C1D1, vehicles_per_hour: 300}
      - {from: D1C1, to: B1A1, vehicles_per_hour: 300}
      - {from: B2B1, to: B1B0, vehicles_per_hour: 200}
    pedestrians:
      - {from: B0B1, to: C2C3, persons_per_hour: 900}
      - {from: A2B2, to: C0D0, persons_per_hour: 600}
  ego:
    route: [A1B1, B1C1, C1D1]
    start: {lane: 1, position_m: 30, speed_mps: 8}
  events:
    - {type: pedestrian_crossing, time_s: 2.0, from: B1B2, to: B1B0, position_m: 2}
