name: test-shelving-0
description: Procedural shelving layout (width=28.76, length=26.02, aisle=1.93, rack_depth=1.78,
  people=8).
seed: 30001000
bounds: [0.0, 0.0, 26.0221, 28.7645]
robot:
  start: [23.8086, 18.1191, 3.1304]
  goal: [4.9551, 23.5489]
  step_limit: 1500
walls: []
obstacles:
- kind: shelving_unit
  shape: box
  position: [19.5977, 25.4058]
  yaw: -1.5708
  size: [1.7833, 3.9781]
- kind: shelving_unit
  shape: box
  position: [16.0907, 25.4058]
  yaw: -1.5708
  size: [1.7833, 3.036]
- kind: shelving_unit
  shape: box
  position: [12.8164, 25.4058]
  yaw: -1.5708
  size: [1.7833, 3.5127]
- kind: shelving_unit
  shape: box
  position: [7.2891, 25.4058]
  yaw: -1.5708
  size: [1.7833, 4.1586]
- kind: shelving_unit
  shape: box
  position: [3.154, 25.4058]
  yaw: -1.5708
  size: [1.7833, 0.7411]
- kind: shelving_unit
  shape: box
  position: [19.9432, 21.6921]
  yaw: -1.5708
  size: [1.7833, 3.2871]
- kind: shelving_unit
  shape: box
  position: [16.4772, 21.6921]
  yaw: -1.5708
  size: [1.7833, 3.645]
- kind: shelving_unit
  shape: box
  position: [12.5311, 21.6921]
  yaw: -1.5708
  size: [1.7833, 4.2474]
- kind: shelving_unit
  shape: box
  position: [7.1435, 21.6921]
  yaw: -1.5708
  size: [1.7833, 3.707]
- kind: shelving_unit
  shape: box
  position: [4.0367, 21.6921]
  yaw: -1.5708
  size: [1.7833, 2.5065]
- kind: shelving_unit
  shape: box
  position: [19.1926, 17.9784]
  yaw: -1.5708
  size: [1.7833, 4.7883]
- kind: shelving_unit
  shape: box
  position: [11.9974, 17.9784]
  yaw: -1.5708
  size: [1.7833, 5.9184]
- kind: shelving_unit
  shape: box
  position: [6.7402, 17.9784]
  yaw: -1.5708
  size: [1.7833, 4.596]
- kind: shelving_unit
  shape: box
  position: [19.2732, 14.2648]
  yaw: -1.5708
  size: [1.7833, 4.6272]
- kind: shelving_unit
  shape: box
  position: [14.4438, 14.2648]
  yaw: -1.5708
  size: [1.7833, 5.0316]
- kind: shelving_unit
  shape: box
  position: [10.2463, 14.2648]
  yaw: -1.5708
  size: [1.7833, 3.3634]
- kind: shelving_unit
  shape: box
  position: [5.674, 14.2648]
  yaw: -1.5708
  size: [1.7833, 5.7811]
- kind: shelving_unit
  shape: box
  position: [20.0645, 10.5511]
  yaw: -1.5708
  size: [1.7833, 3.0446]
- kind: shelving_unit
  shape: box
  position: [14.7816, 10.5511]
  yaw: -1.5708
  size: [1.7833, 3.5378]
- kind: shelving_unit
  shape: box
  position: [11.3467, 10.5511]
  yaw: -1.5708
  size: [1.7833, 3.3321]
- kind: shelving_unit
  shape: box
  position: [6.9325, 10.5511]
  yaw: -1.5708
  size: [1.7833, 5.4962]
- kind: shelving_unit
  shape: box
  position: [3.4839, 10.5511]
  yaw: -1.5708
  size: [1.7833, 1.4009]
- kind: shelving_unit
  shape: box
  position: [19.4504, 6.8374]
  yaw: -1.5708
  size: [1.7833, 4.2728]
- kind: shelving_unit
  shape: box
  position: [15.5742, 6.8374]
  yaw: -1.5708
  size: [1.7833, 3.4796]
- kind: shelving_unit
  shape: box
  position: [12.3172, 6.8374]
  yaw: -1.5708
  size: [1.7833, 3.0343]
- kind: shelving_unit
  shape: box
  position: [8.9527, 6.8374]
  yaw: -1.5708
  size: [1.7833, 3.6947]
- kind: shelving_unit
  shape: box
  position: [5.0646, 6.8374]
  yaw: -1.5708
  size: [1.7833, 4.0815]
speed_zones:
- name: slow
  v_max: 0.51
  polygon:
  - [24.9246, 28.155]
  - [24.9246, 20.9349]
  - [19.2478, 20.9349]
  - [19.2478, 28.155]
people:
- route:
  - [10.1082, 16.038]
  - [3.8853, 16.038]
  speed: 0.427
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [11.2194, 16.1398]
  - [3.2835, 16.1398]
  speed: 1.016
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [24.9964, 27.264]
  - [24.9964, 0.7164]
  speed: 0.944
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [19.1294, 16.1405]
  - [12.5635, 16.1405]
  speed: 0.987
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [24.8462, 27.4102]
  - [24.8462, 2.8422]
  speed: 0.847
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [17.7007, 16.1597]
  - [10.612, 16.1597]
  speed: 0.764
  radius: 0.25
  behaviour: reactive
  loop: false
- route:
  - [21.103, 12.5491]
  - [15.076, 12.5491]
  speed: 0.824
  radius: 0.25
  behaviour: oblivious
  loop: false
- route:
  - [25.1756, 27.5046]
  - [25.1756, 1.463]
  speed: 0.511
  radius: 0.25
  behaviour: reactive
  loop: false
