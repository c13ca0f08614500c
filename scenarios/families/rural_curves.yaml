# Free driving through S-bends with oncoming traffic.
family: rural_curves
count: 10
seed_base: 12000
tags: [rural, curves]
vary:
  ego.start.speed_mps: [12, 20]
  traffic.flows.0.vehicles_per_hour: [200, 700]
base:
  network: ../nets/rural_curvy/rural_curvy.net.xml
  duration_s: 15
  traffic:
    warmup_s: 30
    flows:
      - {from: west, to: west, vehicles_per_hour: 400}
      - {from: east, to: east, vehicles_per_hour: 200}
  ego:
    route: [east]
    start: {lane: 0, position_m: 80, speed_mps: 16}
