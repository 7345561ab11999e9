name: test-doorways-4
description: Procedural doorways layout (width=24.83, length=33.93, walls=1, door=1.15,
  density=0.00, people=4).
seed: 30002004
bounds: [0.0, 0.0, 24.8269, 33.9253]
robot:
  start: [13.7342, 31.1126, -0.0936]
  goal: [15.5177, 2.1374]
  step_limit: 1500
walls:
- start: [24.8269, 14.4973]
  end: [18.2171, 14.4973]
  thickness: 0.2
- start: [17.0663, 14.4973]
  end: [3.3239, 14.4973]
  thickness: 0.2
- start: [2.3053, 14.4973]
  end: [0.0, 14.4973]
  thickness: 0.2
obstacles:
- kind: stacked_goods
  shape: box
  position: [6.903, 28.4694]
  yaw: -2.1579
  size: [1.0458, 0.87]
speed_zones: []
people:
- route:
  - [24.0996, 22.4915]
  - [2.3473, 23.1465]
  speed: 0.948
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.192, 10.7285]
  - [0.6, 10.7008]
  speed: 0.919
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.8016, 8.9919]
  - [1.1371, 8.3326]
  speed: 0.85
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [23.9349, 32.7849]
  - [2.3227, 32.0925]
  speed: 0.434
  radius: 0.25
  behaviour: reactive
  loop: false
