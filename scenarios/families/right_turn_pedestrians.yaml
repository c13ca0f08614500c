# Right turn in a grid town with pedestrians on the sidewalks and crossings.
family: right_turn_pedestrians
count: 10
seed_base: 4000
tags: [right_turn, pedestrians, urban, hard]
vary:
  traffic.pedestrians.0.persons_per_hour: [600, 1800]
  ego.start.speed_mps: [4, 9]
base:
  network: ../nets/grid_town/grid_town.net.xml
  duration_s: 15
  traffic:
    warmup_s: 40
    flows:
      - {from: A1B1, to: C1D1, vehicles_per_hour: 300}
      - {from: C2C1, to: C1C0, vehicles_per_hour: 200}
    pedestrians:
      - {from: B1C1, to: C0D0, persons_per_hour: 1200}
      - {from: C0B0, to: C2D2, persons_per_hour: 600}
  ego:
    route: [B1C1, C1C0]
    start: {lane: 1, position_m: 40, speed_mps: 6}
