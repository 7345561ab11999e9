name: validation-open-2
description: Procedural open layout (width=26.70, length=24.50, density=0.01, people=9).
seed: 20000002
bounds: [0.0, 0.0, 24.4952, 26.698]
robot:
  start: [22.2806, 21.2537, -2.5868]
  goal: [1.8325, 2.685]
  step_limit: 1500
walls: []
obstacles:
- kind: stacked_goods
  shape: box
  position: [10.8852, 11.3013]
  yaw: -2.8056
  size: [1.4034, 1.136]
- kind: stationary_person
  shape: circle
  position: [5.9821, 3.8785]
  radius: 0.25
- kind: shelving_unit
  shape: box
  position: [7.259, 19.9145]
  yaw: -1.5708
  size: [3.7, 0.9746]
- kind: machine
  shape: box
  position: [7.491, 9.4466]
  yaw: -1.5708
  size: [2.0671, 1.9295]
- kind: stationary_person
  shape: circle
  position: [1.4949, 13.943]
  radius: 0.25
speed_zones:
- name: slow
  v_max: 0.49
  polygon:
  - [11.9898, 17.0374]
  - [11.9898, 10.7845]
  - [7.3971, 10.7845]
  - [7.3971, 17.0374]
people:
- route:
  - [19.6468, 25.2523]
  - [22.2321, 13.5404]
  - [18.7925, 2.5153]
  speed: 1.074
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [18.2586, 23.7887]
  - [16.7122, 10.1981]
  - [16.5067, 2.657]
  speed: 1.092
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [4.2546, 25.0097]
  - [4.8111, 10.6345]
  - [7.8422, 2.9321]
  speed: 0.484
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [10.9518, 25.126]
  - [12.4054, 12.2069]
  - [9.9517, 0.617]
  speed: 1.058
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [14.9141, 4.8411]
  - [5.8454, 5.8282]
  speed: 0.492
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [21.9359, 8.8056]
  - [15.4214, 9.8658]
  speed: 0.556
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [20.9257, 25.744]
  - [21.6064, 8.7746]
  - [18.9495, 1.2071]
  speed: 0.854
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [20.3693, 22.9378]
  - [11.4474, 22.4735]
  speed: 0.776
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [16.083, 25.7008]
  - [18.0317, 15.807]
  - [18.6027, 1.3568]
  speed: 0.989
  radius: 0.25
  behaviour: reactive
  loop: false
