name: validation-gap-1
description: Procedural gap layout (width=14.61, length=16.46, gap=1.16, density=0.01,
  people=5).
seed: 20003001
bounds: [0.0, 0.0, 14.6113, 16.4624]
robot:
  start: [2.805, 1.9122, 1.7096]
  goal: [1.952, 13.6678]
  step_limit: 1500
walls:
- start: [14.6113, 7.0925]
  end: [10.3993, 7.0925]
  thickness: 0.2
- start: [9.2442, 7.0925]
  end: [0.0, 7.0925]
  thickness: 0.2
obstacles:
- kind: stacked_goods
  shape: box
  position: [4.3064, 3.1861]
  yaw: 1.611
  size: [1.4145, 1.1941]
- kind: machine
  shape: box
  position: [5.7865, 11.5697]
  yaw: 1.5708
  size: [2.3636, 1.6604]
speed_zones:
- name: slow
  v_max: 0.58
  polygon:
  - [10.3795, 1.7659]
  - [2.3835, 1.7659]
  - [2.3835, 5.9154]
  - [10.3795, 5.9154]
people:
- route:
  - [11.6191, 14.4245]
  - [0.915, 14.0556]
  speed: 0.701
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.4746, 4.6189]
  - [2.8925, 4.3769]
  speed: 1.048
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [13.1598, 5.2463]
  - [2.9196, 5.7735]
  speed: 1.037
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [13.413, 14.7802]
  - [1.5588, 14.7807]
  speed: 0.595
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [12.1488, 5.3596]
  - [2.1043, 5.3694]
  speed: 1.199
  radius: 0.25
  behaviour: reactive
  loop: false
